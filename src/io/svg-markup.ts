/**
 * A small, strict XML tokenizer for SVG documents: elements, attributes, comments, CDATA, processing instructions
 * and text, in one left-to-right pass with no DOM, no regular expressions over the input and no recursion.
 *
 * It is deliberately less than an XML parser, and safer:
 * - a document type declaration (`<!DOCTYPE …>`) is refused, so no DTD, no external subset and no entity definitions
 *   are ever read (nothing like "billion laughs" or XXE can happen);
 * - references decode only the five predefined entities (`&amp; &lt; &gt; &quot; &apos;`) and numeric character
 *   references (`&#38;`, `&#x26;`); any other `&name;` is a well-formedness error (XML 1.0 §4.1: an entity must be
 *   declared, and declarations are refused);
 * - nothing is fetched or evaluated: the tokenizer only reports names and attribute strings;
 * - well-formedness is checked where it matters to the reader: one root element, matching end tags, quoted and unique
 *   attributes, no `<` in attribute values, no text outside the root but whitespace.
 * Errors are `SyntaxError`s with the 0-based character offset (UTF-16 code units) and what was expected.
 * @see XML 1.0 (Fifth Edition), https://www.w3.org/TR/xml/ §2.1–§2.8, §3.1, §4.1, §4.6.
 * @module
 */

/** One attribute of a start tag: its qualified name, decoded value, and the offset of the value's first character. */
export interface MarkupAttribute {
  /** The qualified name as written, e.g. `d`, `xlink:href`. */
  readonly name: string;
  /** The value with references decoded. */
  readonly value: string;
  /** Character offset of the first character of the value in the document (after the opening quote). */
  readonly offset: number;
  /** Whether the raw value contained a reference (then offsets inside `value` no longer match the document). */
  readonly decoded: boolean;
}

/** What {@link scanMarkup} reports, in document order. */
export interface MarkupHandler {
  /** A start tag (or an empty-element tag, then `close` follows at once). */
  open(name: string, attributes: readonly MarkupAttribute[], offset: number): void;
  /** The end of the element opened last. */
  close(name: string, offset: number): void;
}

function syntax(text: string, i: number, what: string): SyntaxError {
  const found = i >= text.length ? 'end of input' : JSON.stringify(text.slice(i, i + 12));
  return new SyntaxError(`parseSVG: expected ${what} at offset ${i}, found ${found}`);
}

/** A construct that is refused on purpose (not a typo in the markup). */
function refused(i: number, what: string): SyntaxError {
  return new SyntaxError(`parseSVG: ${what} at offset ${i}`);
}

function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13;
}

/** XML NameStartChar, simplified to ASCII letters, `_`, `:` and every non-ASCII code unit. */
function isNameStart(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c === 58 || c >= 0x80;
}

function isNameChar(c: number): boolean {
  return isNameStart(c) || (c >= 48 && c <= 57) || c === 45 || c === 46;
}

const PREDEFINED: Readonly<Record<string, string>> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'" };

/**
 * Decodes the references in `raw` (a piece of `text` starting at `start`): the five predefined entities and numeric
 * character references; anything else is refused with its offset.
 */
function decode(text: string, raw: string, start: number): string {
  let out = '';
  let from = 0;
  for (let i = raw.indexOf('&'); i >= 0; i = raw.indexOf('&', from)) {
    out += raw.slice(from, i);
    const end = raw.indexOf(';', i);
    if (end < 0 || end - i > 12) throw syntax(text, start + i, 'a reference ending in ";"');
    const name = raw.slice(i + 1, end);
    let ch: string | undefined;
    if (name.startsWith('#')) {
      const hex = name[1] === 'x';
      const digits = name.slice(hex ? 2 : 1);
      const valid = digits.length > 0 && (hex ? /^[0-9a-fA-F]+$/ : /^[0-9]+$/).test(digits);
      const code = valid ? Number.parseInt(digits, hex ? 16 : 10) : Number.NaN;
      const allowed =
        code === 9 ||
        code === 10 ||
        code === 13 ||
        (code >= 0x20 && code <= 0xd7ff) ||
        (code >= 0xe000 && code <= 0xfffd) ||
        (code >= 0x10000 && code <= 0x10ffff);
      if (!allowed) throw syntax(text, start + i, 'a character reference to a legal XML character');
      ch = String.fromCodePoint(code);
    } else {
      ch = Object.hasOwn(PREDEFINED, name) ? PREDEFINED[name] : undefined;
      if (ch === undefined) {
        throw refused(
          start + i,
          `the entity "&${name};" is not declared (only &amp; &lt; &gt; &quot; &apos; and character references are decoded; DTDs and entity declarations are refused)`,
        );
      }
    }
    out += ch;
    from = end + 1;
  }
  return out + raw.slice(from);
}

/**
 * Scans `text` as an XML document and reports its elements to `handler`. Comments, processing instructions (the XML
 * declaration included), CDATA sections and character data are checked and skipped; references in text are
 * checked as in attributes. `maxDepth` bounds the element nesting (the reader's limit).
 * @throws SyntaxError with the offset for malformed markup, a `<!DOCTYPE`, an undeclared entity, a mismatched or
 *   missing end tag, a duplicate attribute, more than one root element or non-space text outside it; RangeError
 *   when the nesting exceeds `maxDepth`.
 * @example
 * ```ts
 * scanMarkup('<svg><path d="M0 0L1 1"/></svg>', { open: (n) => console.log(n), close: () => {} }, 64); // svg, path
 * ```
 */
export function scanMarkup(text: string, handler: MarkupHandler, maxDepth: number): void {
  const stack: string[] = [];
  let roots = 0;
  let i = 0;
  const n = text.length;
  if (text.charCodeAt(0) === 0xfeff) i = 1; // a byte order mark
  while (i < n) {
    const lt = text.indexOf('<', i);
    const textEnd = lt < 0 ? n : lt;
    if (textEnd > i) {
      const chunk = text.slice(i, textEnd);
      if (stack.length === 0) {
        for (let k = 0; k < chunk.length; k++) {
          if (!isSpace(chunk.charCodeAt(k)))
            throw syntax(text, i + k, 'markup (only whitespace may be outside the root element)');
        }
      } else if (chunk.includes('&')) {
        decode(text, chunk, i);
      }
    }
    if (lt < 0) break;
    i = lt;
    if (text.startsWith('<!--', i)) {
      const end = text.indexOf('-->', i + 4);
      if (end < 0) throw syntax(text, i, 'a comment closed by "-->"');
      i = end + 3;
    } else if (text.startsWith('<![CDATA[', i)) {
      if (stack.length === 0) throw syntax(text, i, 'a CDATA section inside the root element');
      const end = text.indexOf(']]>', i + 9);
      if (end < 0) throw syntax(text, i, 'a CDATA section closed by "]]>"');
      i = end + 3;
    } else if (text.startsWith('<?', i)) {
      const end = text.indexOf('?>', i + 2);
      if (end < 0) throw syntax(text, i, 'a processing instruction closed by "?>"');
      i = end + 2;
    } else if (text.startsWith('<!', i)) {
      if (text.startsWith('<!DOCTYPE', i)) {
        throw refused(i, 'a document type declaration (<!DOCTYPE …>) is refused: no DTDs, no entity declarations');
      }
      throw syntax(text, i, 'a comment or CDATA section after "<!"');
    } else if (text.charCodeAt(i + 1) === 47) {
      // End tag.
      const start = i;
      let j = i + 2;
      const nameStart = j;
      while (j < n && isNameChar(text.charCodeAt(j))) j++;
      const name = text.slice(nameStart, j);
      while (j < n && isSpace(text.charCodeAt(j))) j++;
      if (text.charCodeAt(j) !== 62) throw syntax(text, j, '">" closing the end tag');
      const open = stack.pop();
      if (open === undefined) throw syntax(text, start, 'no end tag here (no element is open)');
      if (open !== name) throw syntax(text, start, `the end tag </${open}>`);
      handler.close(name, start);
      i = j + 1;
    } else {
      if (stack.length === 0 && ++roots > 1) {
        throw syntax(text, i, 'the end of the document (only one root element is allowed)');
      }
      i = startTag(text, i, stack, handler, maxDepth);
    }
  }
  if (stack.length > 0) throw syntax(text, n, `the end tag </${stack[stack.length - 1]}>`);
  if (roots === 0) throw syntax(text, n, 'a root element');
}

/** Reads a start tag at `i` ("<") and reports it; returns the offset after it. */
function startTag(text: string, i: number, stack: string[], handler: MarkupHandler, maxDepth: number): number {
  const n = text.length;
  const start = i;
  let j = i + 1;
  if (!isNameStart(text.charCodeAt(j))) throw syntax(text, j, 'an element name');
  while (j < n && isNameChar(text.charCodeAt(j))) j++;
  const name = text.slice(i + 1, j);
  const attributes: MarkupAttribute[] = [];
  const seen = new Set<string>();
  for (;;) {
    const before = j;
    while (j < n && isSpace(text.charCodeAt(j))) j++;
    const c = text.charCodeAt(j);
    if (c === 62 || (c === 47 && text.charCodeAt(j + 1) === 62)) {
      const empty = c === 47;
      if (stack.length >= maxDepth) {
        throw new RangeError(`parseSVG: elements nest deeper than ${maxDepth} at offset ${start}`);
      }
      stack.push(name);
      handler.open(name, attributes, start);
      const after = j + (empty ? 2 : 1);
      if (empty) {
        stack.pop();
        handler.close(name, start);
      }
      return after;
    }
    if (j === before) throw syntax(text, j, 'whitespace, ">" or "/>"');
    if (!isNameStart(c)) throw syntax(text, j, 'an attribute name');
    const nameStart = j;
    while (j < n && isNameChar(text.charCodeAt(j))) j++;
    const attribute = text.slice(nameStart, j);
    if (seen.has(attribute)) throw syntax(text, nameStart, `no second "${attribute}" attribute on <${name}>`);
    seen.add(attribute);
    while (j < n && isSpace(text.charCodeAt(j))) j++;
    if (text.charCodeAt(j) !== 61) throw syntax(text, j, `"=" after the attribute name "${attribute}"`);
    j++;
    while (j < n && isSpace(text.charCodeAt(j))) j++;
    const quote = text.charCodeAt(j);
    if (quote !== 34 && quote !== 39) throw syntax(text, j, 'a quoted attribute value');
    const valueStart = j + 1;
    const end = text.indexOf(quote === 34 ? '"' : "'", valueStart);
    if (end < 0) throw syntax(text, j, 'the closing quote of the attribute value');
    const raw = text.slice(valueStart, end);
    const lt = raw.indexOf('<');
    if (lt >= 0) throw syntax(text, valueStart + lt, 'no "<" in an attribute value');
    const hasReference = raw.includes('&');
    attributes.push({
      name: attribute,
      value: hasReference ? decode(text, raw, valueStart) : raw,
      offset: valueStart,
      decoded: hasReference,
    });
    j = end + 1;
  }
}
