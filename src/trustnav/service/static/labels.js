// Label placement on the floor plan: every box is checked against every box placed before it, so
// no two labels (names, room names, badges) ever overlap; a label that fits nowhere is not drawn.

import { svg } from "./state.js";

export const MARKER_R = 6; // object dot radius, screen pixels

const overlaps = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

export class Placer {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.boxes = [];
  }

  free(box) {
    if (box.x < 1 || box.y < 1 || box.x + box.w > this.width - 1 || box.y + box.h > this.height - 1) return false;
    return !this.boxes.some((other) => overlaps(other, box));
  }

  take(box) {
    this.boxes.push(box);
  }
}

export function measure(parent, text, attributes) {
  const node = svg("text", { x: 0, y: 0, ...attributes }, parent);
  const lines = Array.isArray(text) ? text : [text];
  if (lines.length === 1) node.textContent = lines[0];
  else lines.forEach((line, i) => { svg("tspan", { x: 0, dy: i === 0 ? 0 : "1.1em" }, node).textContent = line; });
  const box = node.getBBox();
  return { node, w: box.width, h: box.height, dx: box.x, dy: box.y };
}

export function placeText(label, x, y) {
  label.node.setAttribute("x", String(x - label.dx));
  label.node.setAttribute("y", String(y - label.dy));
  for (const tspan of label.node.querySelectorAll("tspan")) tspan.setAttribute("x", String(x - label.dx));
  label.node.dataset.box = "1";
}

function aroundMarker(px, py, w, h, distances) {
  // Box corners around a dot: beside it first, then farther out (drawn with a leader line).
  const spots = [];
  for (const d of distances) {
    const r = MARKER_R + 2 + d;
    const q = r * 0.72;
    spots.push(
      [px + r, py - h / 2, d], [px - r - w, py - h / 2, d], [px - w / 2, py - r - h, d], [px - w / 2, py + r, d],
      [px + q, py - q - h, d], [px + q, py + q, d], [px - q - w, py - q - h, d], [px - q - w, py + q, d],
    );
  }
  return spots;
}

export function leader(parent, px, py, box, cls) {
  const x = Math.min(Math.max(px, box.x), box.x + box.w);
  const y = Math.min(Math.max(py, box.y), box.y + box.h);
  svg("line", { class: cls, x1: px, y1: py, x2: x, y2: y }, parent);
}

export function placeAround(label, px, py, placer, distances, leaders) {
  for (const [x, y, d] of aroundMarker(px, py, label.w, label.h, distances)) {
    const box = { x: x - 1, y: y - 1, w: label.w + 2, h: label.h + 2 };
    if (!placer.free(box)) continue;
    placer.take(box);
    placeText(label, x, y);
    if (d > 0) leader(leaders, px, py, box, "leader");
    return true;
  }
  return false;
}
