/**
 * The embed entry point, built as dist/perspective-lab.js: one ES module that defines
 * `<perspective-lab>`. An article page adds one script tag and any number of elements.
 */
import { definePerspectiveLab } from './element';

export { PerspectiveLabElement, definePerspectiveLab } from './element';

definePerspectiveLab();
