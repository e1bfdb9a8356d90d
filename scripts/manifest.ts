/**
 * The Custom Elements Manifest (schema 2.1.0) of `<perspective-lab>`, generated from the one
 * place that documents the element: the JSDoc tags on `PerspectiveLabElement`
 * (src/embed/element.ts: @tag, @summary, @attr, @fires, @cssprop, @csspart) and the doc comments
 * of its public members. `npm run build` writes dist/custom-elements.json for the package;
 * `npm run docs` writes docs/custom-elements.json and docs/element-reference.md from it
 * (scripts/generatedDocs.ts).
 *
 * (The Custom Elements Manifest analyzer does this from the same tags, but its dependencies ask
 * to run install scripts, which a clean `npm ci` here would warn about.)
 */
import { readFileSync } from 'node:fs';

interface Attribute {
  name: string;
  type?: { text: string };
  description: string;
  fieldName?: string;
}
interface Member {
  kind: 'field' | 'method';
  name: string;
  static?: boolean;
  readonly?: boolean;
  description: string;
  type?: { text: string };
}
interface Manifest {
  schemaVersion: string;
  readme: string;
  modules: {
    kind: 'javascript-module';
    path: string;
    declarations: {
      kind: 'class';
      name: string;
      tagName: string;
      customElement: true;
      summary: string;
      description: string;
      superclass: { name: string };
      attributes: Attribute[];
      members: Member[];
      events: { name: string; type: { text: string }; description: string }[];
      cssProperties: { name: string; default?: string; description: string }[];
      cssParts: { name: string; description: string }[];
    }[];
    exports: (
      | { kind: 'js'; name: string; declaration: { name: string; module: string } }
      | {
          kind: 'custom-element-definition';
          name: string;
          declaration: { name: string; module: string };
        }
    )[];
  }[];
}

const SOURCE = 'src/embed/element.ts';
/** The module the package ships the element in: what the manifest names (it is in the tarball). */
const MODULE = 'dist/perspective-lab.js';

/** The text of a JSDoc comment, without its stars. */
function clean(comment: string): string {
  return comment
    .replace(/^\/\*\*|\*\/$/g, '')
    .split('\n')
    .map((l) => l.replace(/^\s*\* ?/, ''))
    .join('\n')
    .trim();
}

export function buildManifest(source = readFileSync(SOURCE, 'utf8')): Manifest {
  const classAt = source.indexOf('export class PerspectiveLabElement');
  const docStart = source.lastIndexOf('/**', classAt);
  const doc = clean(source.slice(docStart, source.indexOf('*/', docStart) + 2));
  const lines = doc.split('\n');
  const prose = lines
    .filter((l) => !l.startsWith('@'))
    .join('\n')
    .trim();
  const tag = (name: string) =>
    lines.filter((l) => l.startsWith(`@${name} `)).map((l) => l.slice(name.length + 2));
  const attributes: Attribute[] = tag('attr').map((t) => {
    const m = /^\{([^}]*)\}\s+(\S+)\s+-\s+(.*)$/.exec(t);
    if (!m) throw new Error(`bad @attr: ${t}`);
    const type = m[1]!.includes('|')
      ? m[1]!
          .split('|')
          .map((v) => `'${v}'`)
          .join(' | ')
      : m[1]!;
    return { name: m[2]!, type: { text: type }, description: m[3]! };
  });
  const events = tag('fires').map((t) => {
    const m = /^\{([^}]*)\}\s+(\S+)\s+-\s+(.*)$/.exec(t);
    if (!m) throw new Error(`bad @fires: ${t}`);
    return { name: m[2]!, type: { text: m[1]! }, description: m[3]! };
  });
  const cssProperties = tag('cssprop').map((t) => {
    const m = /^\[([^=\]]+)=([^\]]*)\]\s+-\s+(.*)$/.exec(t);
    if (!m) throw new Error(`bad @cssprop: ${t}`);
    return { name: m[1]!, default: m[2]!, description: m[3]! };
  });
  const cssParts = tag('csspart').map((t) => {
    const m = /^(\S+)\s+-\s+(.*)$/.exec(t);
    if (!m) throw new Error(`bad @csspart: ${t}`);
    return { name: m[1]!, description: m[2]! };
  });
  // Public members: a doc comment, then `static`/`get` and a name, at the class's indentation.
  const members: Member[] = [];
  const body = source.slice(classAt);
  const memberRe = /\n {2}\/\*\*([\s\S]*?)\*\/\n {2}(static )?(get )?([a-zA-Z]\w*)(\(|<)/g;
  for (let m; (m = memberRe.exec(body));) {
    const name = m[4]!;
    if (['connectedCallback', 'disconnectedCallback', 'attributeChangedCallback'].includes(name))
      continue;
    const description = clean(`/**${m[1]}*/`).replace(/\n/g, ' ');
    members.push({
      kind: m[3] ? 'field' : 'method',
      name,
      ...(m[2] ? { static: true } : {}),
      ...(m[3] ? { readonly: true } : {}),
      description,
    });
  }
  return {
    schemaVersion: '2.1.0',
    readme: 'README.md',
    modules: [
      {
        kind: 'javascript-module',
        path: MODULE,
        declarations: [
          {
            kind: 'class',
            name: 'PerspectiveLabElement',
            tagName: tag('tag')[0] ?? 'perspective-lab',
            customElement: true,
            summary: tag('summary')[0] ?? '',
            description: prose,
            superclass: { name: 'HTMLElement' },
            attributes,
            members,
            events,
            cssProperties,
            cssParts,
          },
        ],
        exports: [
          {
            kind: 'js',
            name: 'PerspectiveLabElement',
            declaration: { name: 'PerspectiveLabElement', module: MODULE },
          },
          {
            kind: 'custom-element-definition',
            name: 'perspective-lab',
            declaration: { name: 'PerspectiveLabElement', module: MODULE },
          },
        ],
      },
    ],
  };
}

const cell = (s: string) => s.replace(/\|/g, '\\|');

/** The manifest as a Markdown reference page. */
export function manifestMarkdown(manifest: Manifest): string {
  const el = manifest.modules[0]!.declarations[0]!;
  return [
    `# \`<${el.tagName}>\` reference`,
    '',
    '<!-- Generated by `npm run docs` from the JSDoc tags of src/embed/element.ts (scripts/manifest.ts). Do not edit by hand. -->',
    '',
    el.description,
    '',
    'The contract behind these names, with the meaning of every state key and of `derived`, is [embed-api.md](embed-api.md).',
    '',
    '## Attributes',
    '',
    '| attribute | values | meaning |',
    '| --- | --- | --- |',
    ...el.attributes.map(
      (a) => `| \`${a.name}\` | \`${cell(a.type?.text ?? '')}\` | ${cell(a.description)} |`,
    ),
    '',
    '## Properties and methods',
    '',
    '| member | kind | meaning |',
    '| --- | --- | --- |',
    ...el.members.map(
      (m) =>
        `| \`${m.static ? 'PerspectiveLabElement.' : 'el.'}${m.name}${m.kind === 'method' ? '()' : ''}\` | ${m.static ? 'static ' : ''}${m.kind === 'field' ? 'property (read only)' : 'method'} | ${cell(m.description)} |`,
    ),
    '',
    '## Events',
    '',
    '| event | type | meaning |',
    '| --- | --- | --- |',
    ...el.events.map(
      (e) => `| \`${e.name}\` | \`${cell(e.type.text)}\` | ${cell(e.description)} |`,
    ),
    '',
    '## Styling: CSS custom properties',
    '',
    'Set them on the element (or any ancestor); they are the only styles of the host page that reach inside.',
    '',
    '| property | default | meaning |',
    '| --- | --- | --- |',
    ...el.cssProperties.map(
      (p) => `| \`${p.name}\` | \`${cell(p.default ?? '')}\` | ${cell(p.description)} |`,
    ),
    '',
    '## Styling: parts',
    '',
    'Style them with `perspective-lab::part(NAME) { … }`.',
    '',
    '| part | what it is |',
    '| --- | --- |',
    ...el.cssParts.map((p) => `| \`${p.name}\` | ${cell(p.description)} |`),
    '',
  ].join('\n');
}

/** The choices of an attribute whose type is a union of string literals (`'a' | 'b'`), or null. */
function choices(type: string | undefined): string[] | null {
  if (!type) return null;
  const parts = type.split('|').map((p) => p.trim());
  return parts.every((p) => /^'[^']*'$/.test(p)) ? parts.map((p) => p.slice(1, -1)) : null;
}

/** Each attribute as editors' data describes it: its choices, if a union of names, and whether boolean. */
function editorAttributes(manifest: Manifest) {
  const el = manifest.modules[0]!.declarations[0]!;
  return el.attributes.map((a) => ({
    name: a.name,
    description: a.description,
    values: choices(a.type?.text),
    boolean: a.type?.text === 'boolean',
  }));
}

/**
 * The manifest as JetBrains web-types (WebStorm and the other IDEs complete the tag, its
 * attributes with their choices, and its event in HTML and framework templates).
 */
export function webTypes(manifest: Manifest, version: string): unknown {
  const el = manifest.modules[0]!.declarations[0]!;
  return {
    $schema: 'https://raw.githubusercontent.com/JetBrains/web-types/master/schema/web-types.json',
    name: 'perspective-lab',
    version,
    'description-markup': 'markdown',
    contributions: {
      html: {
        elements: [
          {
            name: el.tagName,
            description: el.summary,
            attributes: editorAttributes(manifest).map((a) => ({
              name: a.name,
              description: a.description,
              value: { type: a.boolean ? 'boolean' : 'string', kind: 'plain' },
              ...(a.values ? { values: a.values.map((name) => ({ name })) } : {}),
            })),
            events: el.events.map((e) => ({ name: e.name, description: e.description })),
          },
        ],
      },
    },
  };
}

/** The manifest as VS Code's HTML custom data (completion and hover for the tag and attributes). */
export function htmlCustomData(manifest: Manifest): unknown {
  const el = manifest.modules[0]!.declarations[0]!;
  return {
    version: 1.1,
    tags: [
      {
        name: el.tagName,
        description: el.summary,
        attributes: editorAttributes(manifest).map((a) => ({
          name: a.name,
          description: a.description,
          ...(a.values ? { values: a.values.map((name) => ({ name })) } : {}),
          ...(a.boolean ? { valueSet: 'v' } : {}),
        })),
      },
    ],
  };
}
