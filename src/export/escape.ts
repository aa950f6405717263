// The one escaping helper of the exporters' markup: every attribute value and text node the SVG
// and CSS exports write that is not a number or a constant of their own goes through it.
// Reference: XML 1.0 (Fifth Edition), §2.2 (Char: the characters a document may hold at all,
// even as references), §2.4 (& and < in character data, ]]>), §3.3.3 (attribute-value
// normalisation turns tab, line feed and carriage return into spaces unless written as
// character references).

/** Characters XML 1.0 cannot hold in any form: C0 controls but tab, LF and CR; unpaired surrogates; U+FFFE, U+FFFF. */
const NOT_XML = /[\u0000-\u0008\u000b\u000c\u000e-\u001f\ufffe\uffff]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g;

const REFERENCE: Record<string, string> = {
  '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;', '\t': '&#9;', '\n': '&#10;', '\r': '&#13;',
};

/**
 * `s` as an XML attribute value (between either quote) that reads back as itself, in XML and in
 * HTML's inline SVG alike: & < > " ' as references, tab, LF and CR as character references (so
 * attribute normalisation keeps them), and the characters XML cannot hold at all replaced by
 * U+FFFD.
 */
export function escapeXml(s: string): string {
  return String(s).replace(NOT_XML, '\ufffd').replace(/[&<>"'\t\n\r]/g, (c) => REFERENCE[c]);
}

/**
 * `s` as element content (a <style> sheet, a <title>): & < > as references, so that neither
 * `]]>` nor `</style>` can close anything, and the characters XML cannot hold replaced by U+FFFD.
 * Line breaks stay as they are (element content is not normalised).
 */
export function escapeXmlText(s: string): string {
  return String(s).replace(NOT_XML, '\ufffd').replace(/[&<>\r]/g, (c) => REFERENCE[c]);
}
