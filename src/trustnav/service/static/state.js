// What the page knows (the map, the view, the result) and small DOM helpers shared by its modules.

const SVG_NS = "http://www.w3.org/2000/svg";

export const state = {
  token: "",
  map: null,
  mapVersion: null, // the server's map_version, once known
  fingerprint: "", // a hash of the map document this page draws
  start: null, // {x, y} in map metres
  instruction: "",
  answers: [],
  turns: [], // the clarification dialogue so far: {question, answer, rule, risk, unmatched}
  result: null,
  view: null, // {k: pixels per metre, x0: map x at the left edge, y1: map y at the top edge}
  fitK: 1,
  size: { w: 800, h: 500 },
  hot: "", // the object id highlighted from a list, a button or the map
};

export const $ = (id) => document.getElementById(id);

export function svg(tag, attributes, parent) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (parent) parent.appendChild(node);
  return node;
}

export function html(tag, attributes, text, parent) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (text !== undefined) node.textContent = text;
  if (parent) parent.appendChild(node);
  return node;
}

export const kindName = (type) => type.replace(/_/g, " ");

export function findingsOf(result) {
  // The findings arrive as the explanation's list; a server without it sends only flag texts.
  if (result.explanation) return result.explanation.findings;
  return result.risk.flags.map((text) => ({ kind: "note", mention: null, text, objects: [], suggestion: null, suggested: [] }));
}
