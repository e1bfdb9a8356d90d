/**
 * An element's status line: what its attributes refused, each kept until that attribute
 * changes (a later click in the panel does not erase it), then the panel's own last message (a
 * field's refusal, cleared when the panel has nothing more to say). Before the shadow root has
 * its line, messages go to the console.
 */
export class StatusLine {
  #line: HTMLElement | null = null;
  readonly #attributes = new Map<string, string>();
  #panel: string | null = null;

  /** Where the line is shown, once the element has drawn its shell. */
  attach(line: HTMLElement): void {
    this.#line = line;
    this.#show();
  }

  /** An attribute's refusal (`message`), or null once it is accepted. */
  attribute(name: string, message: string | null): void {
    if (message === null) {
      if (!this.#attributes.delete(name)) return;
    } else this.#attributes.set(name, message);
    this.#show();
  }

  /** Refusals of state keys given as text (`key: …` each), replacing those of the same keys. */
  keys(given: readonly string[], refusals: readonly string[]): void {
    for (const k of given) this.#attributes.delete(k);
    for (const m of refusals) this.#attributes.set(m.split(':')[0] ?? m, m);
    this.#show();
  }

  /** The panel's own message, or null. */
  panel(message: string | null): void {
    this.#panel = message;
    this.#show();
  }

  /** What the line says now ('' when all is well). */
  get text(): string {
    return [...this.#attributes.values(), ...(this.#panel ? [this.#panel] : [])].join(' · ');
  }

  #show(): void {
    const text = this.text;
    if (this.#line) this.#line.textContent = text;
    else if (text) console.error(`<perspective-lab>: ${text}`);
  }
}
