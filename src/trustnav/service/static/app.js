// The trustnav try-it page: draws the map in service, sends instructions, shows the decision and
// why. Plain DOM and SVG, no libraries; the token stays in this page's memory only.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const MARKER_R = 6; // object dot radius, screen pixels
const FIT_PAD = 24; // screen pixels around the home when it is fitted
const ZOOM_STEP = 1.4;
const MAX_ZOOM = 16; // times the fitted scale
const DRAG_PIXELS = 4; // a press that moves less than this is a click (moves the start)

// Kinds are coloured by what they are for; a kind matches a group by one of its words (the last
// word first: a "coffee table" is a table, a "coffee machine" an appliance). Colours: Okabe-Ito.
const KIND_GROUPS = [
  ["seating", "#d55e00", "chair sofa couch armchair stool bench seat recliner ottoman settee"],
  ["tables and desks", "#8c6d1f", "table desk counter island nightstand workbench"],
  ["beds", "#cc79a7", "bed crib cot bunk"],
  ["storage", "#009e73", "shelf bookshelf bookcase cabinet wardrobe closet dresser drawer rack box chest cupboard locker"],
  ["appliances", "#0072b2", "fridge refrigerator freezer oven microwave stove cooker dishwasher washer dryer machine kettle toaster"],
  ["water", "#56b4e9", "sink toilet bath bathtub shower basin tub"],
  ["electronics", "#6a3d9a", "tv television computer monitor printer speaker console router station charger"],
  ["lights", "#e69f00", "lamp light"],
  ["doors and windows", "#555555", "door window"],
];
const OTHER_KIND = ["other", "#8a8f98"];
const KIND_WORDS = new Map(KIND_GROUPS.flatMap(([name, colour, words]) => words.split(" ").map((w) => [w, [name, colour]])));

const SCORES = [
  ["ambiguity", "Ambiguity"],
  ["hallucination", "Hallucination"],
  ["semantic_conflict", "Semantic conflict"],
  ["overall", "Overall risk R"],
];

const state = {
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

const $ = (id) => document.getElementById(id);

function svg(tag, attributes, parent) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (parent) parent.appendChild(node);
  return node;
}

function html(tag, attributes, text, parent) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (text !== undefined) node.textContent = text;
  if (parent) parent.appendChild(node);
  return node;
}

class HttpError extends Error {
  constructor(status, detail) {
    super(`${status}: ${detail}`);
    this.status = status;
  }
}

async function call(method, path, body) {
  const headers = { Accept: "application/json" };
  if (state.token) headers.Authorization = `Bearer ${state.token}`;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(path, {
    method,
    headers,
    cache: "no-store",
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await response.text();
  let payload = null;
  try {
    payload = JSON.parse(text);
  } catch {
    payload = null;
  }
  if (!response.ok) {
    const detail = payload && typeof payload.detail === "string" ? payload.detail : response.statusText;
    throw new HttpError(response.status, detail);
  }
  return { payload, text, headers: response.headers };
}

function fingerprintOf(text) {
  // FNV-1a over the map document: enough to notice that the map changed.
  let hash = 0x811c9dc5;
  for (let i = 0; i < text.length; i += 1) {
    hash ^= text.charCodeAt(i);
    hash = Math.imul(hash, 0x01000193) >>> 0;
  }
  return hash.toString(16).padStart(8, "0");
}

function setStatus(text, kind) {
  const status = $("status");
  status.textContent = text;
  status.className = kind || "";
}

function showError(text) {
  const error = $("error");
  error.textContent = text;
  error.hidden = !text;
}

function showNotice(text) {
  const notice = $("notice");
  notice.textContent = text;
  notice.hidden = !text;
}

const kindName = (type) => type.replace(/_/g, " ");

function kindGroup(type) {
  const words = type.toLowerCase().split(/[_\s\-]+/).filter(Boolean).reverse();
  for (const word of words) {
    const found = KIND_WORDS.get(word) || KIND_WORDS.get(word.replace(/e?s$/, ""));
    if (found) return found;
  }
  return OTHER_KIND;
}

// ---- the map's geometry -------------------------------------------------------------------

function roomOutline(room, objectsById) {
  if (Array.isArray(room.polygon) && room.polygon.length >= 3) return room.polygon;
  const points = room.objects.map((id) => objectsById.get(id)).filter(Boolean).map((o) => o.position);
  if (points.length === 0) return null;
  const xs = points.map((p) => p.x);
  const ys = points.map((p) => p.y);
  const [x0, x1, y0, y1] = [Math.min(...xs) - 0.4, Math.max(...xs) + 0.4, Math.min(...ys) - 0.4, Math.max(...ys) + 0.4];
  return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
}

function centroid(points) {
  let area = 0;
  let cx = 0;
  let cy = 0;
  points.forEach(([x0, y0], i) => {
    const [x1, y1] = points[(i + 1) % points.length];
    const cross = x0 * y1 - x1 * y0;
    area += cross;
    cx += (x0 + x1) * cross;
    cy += (y0 + y1) * cross;
  });
  if (Math.abs(area) < 1e-9) {
    return [points.reduce((s, p) => s + p[0], 0) / points.length, points.reduce((s, p) => s + p[1], 0) / points.length];
  }
  return [cx / (3 * area), cy / (3 * area)];
}

function inside([x, y], polygon) {
  let hit = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i, i += 1) {
    const [xi, yi] = polygon[i];
    const [xj, yj] = polygon[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) hit = !hit;
  }
  return hit;
}

function roomNames(rooms) {
  // Rooms that share a type are told apart by their id, as the server's messages do.
  const counts = new Map();
  for (const room of rooms) counts.set(room.type.toLowerCase(), (counts.get(room.type.toLowerCase()) || 0) + 1);
  return new Map(rooms.map((room) => {
    if (counts.get(room.type.toLowerCase()) === 1) return [room.id, room.type];
    const words = room.id.split(/[_\-\s]+/).filter(Boolean);
    return [room.id, words.map((w) => w.charAt(0).toUpperCase() + w.slice(1)).join(" ")];
  }));
}

function prepareMap(map) {
  const objectsById = new Map(map.objects.map((o) => [o.id, o]));
  const roomOf = new Map();
  for (const room of map.rooms) for (const id of room.objects) roomOf.set(id, room.id);
  const outlines = map.rooms.map((room) => [room, roomOutline(room, objectsById)]).filter(([, o]) => o);
  const xs = [];
  const ys = [];
  for (const [, outline] of outlines) for (const [x, y] of outline) { xs.push(x); ys.push(y); }
  for (const o of map.objects) { xs.push(o.position.x); ys.push(o.position.y); }
  if (map.start) { xs.push(map.start.x); ys.push(map.start.y); }
  if (xs.length === 0) { xs.push(0); ys.push(0); }
  const bounds = { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
  return { objectsById, roomOf, outlines, bounds, names: roomNames(map.rooms) };
}

// ---- view: pixels per metre and the map point at the top-left corner -------------------------

const toPx = (x, y) => [(x - state.view.x0) * state.view.k, (state.view.y1 - y) * state.view.k];
const fromPx = (px, py) => ({ x: px / state.view.k + state.view.x0, y: state.view.y1 - py / state.view.k });

function measureCanvas() {
  const floor = $("floor");
  const width = Math.max(280, Math.floor(floor.getBoundingClientRect().width));
  const b = state.geometry.bounds;
  const spanX = Math.max(b.maxX - b.minX, 1);
  const spanY = Math.max(b.maxY - b.minY, 1);
  const wanted = ((width - 2 * FIT_PAD) * spanY) / spanX + 2 * FIT_PAD;
  const height = Math.round(Math.min(Math.max(wanted, 300), Math.max(window.innerHeight * 0.75, 300)));
  state.size = { w: width, h: height };
  floor.setAttribute("viewBox", `0 0 ${width} ${height}`);
  floor.style.height = `${height}px`;
}

function fit() {
  measureCanvas();
  const b = state.geometry.bounds;
  const spanX = Math.max(b.maxX - b.minX, 1);
  const spanY = Math.max(b.maxY - b.minY, 1);
  const k = Math.min((state.size.w - 2 * FIT_PAD) / spanX, (state.size.h - 2 * FIT_PAD) / spanY);
  state.fitK = k;
  state.view = {
    k,
    x0: b.minX - (state.size.w / k - spanX) / 2,
    y1: b.maxY + (state.size.h / k - spanY) / 2,
  };
}

function zoomAt(factor, px, py) {
  const anchor = fromPx(px, py);
  const k = Math.min(Math.max(state.view.k * factor, state.fitK * 0.5), state.fitK * MAX_ZOOM);
  state.view = { k, x0: anchor.x - px / k, y1: anchor.y + py / k };
  render();
}

function pan(dx, dy) {
  state.view = { ...state.view, x0: state.view.x0 - dx / state.view.k, y1: state.view.y1 + dy / state.view.k };
  render();
}

// ---- label placement: every box is checked against every box placed before it -----------------

const overlaps = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

class Placer {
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

function measure(parent, text, attributes) {
  const node = svg("text", { x: 0, y: 0, ...attributes }, parent);
  const lines = Array.isArray(text) ? text : [text];
  if (lines.length === 1) node.textContent = lines[0];
  else lines.forEach((line, i) => { svg("tspan", { x: 0, dy: i === 0 ? 0 : "1.1em" }, node).textContent = line; });
  const box = node.getBBox();
  return { node, w: box.width, h: box.height, dx: box.x, dy: box.y };
}

function placeText(label, x, y) {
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

function leader(parent, px, py, box, cls) {
  const x = Math.min(Math.max(px, box.x), box.x + box.w);
  const y = Math.min(Math.max(py, box.y), box.y + box.h);
  svg("line", { class: cls, x1: px, y1: py, x2: x, y2: y }, parent);
}

// ---- drawing ---------------------------------------------------------------------------------

function objectStates() {
  const result = state.result;
  const marks = new Map();
  const add = (id, cls) => { if (!marks.has(id)) marks.set(id, new Set()); marks.get(id).add(cls); };
  if (!result) return marks;
  for (const id of result.plan) add(id, "on-route");
  if (result.decision === "clarify") for (const c of result.candidates || []) add(c.id, "candidate");
  for (const finding of findingsOf(result)) {
    if (finding.kind === "semantic_conflict") for (const id of finding.objects) add(id, "conflict");
    for (const id of finding.suggested || []) add(id, "suggested");
  }
  return marks;
}

function render() {
  if (!state.map || !state.view) return;
  const floor = $("floor");
  floor.replaceChildren();
  const { w, h } = state.size;
  const geometry = state.geometry;
  const defs = svg("defs", {}, floor);
  const arrow = svg("marker", { id: "arrow", viewBox: "0 0 10 10", refX: 8, refY: 5, markerWidth: 7, markerHeight: 7, orient: "auto" }, defs);
  svg("path", { d: "M0,0 L10,5 L0,10 z", class: "arrow-head" }, arrow);
  const layers = {};
  for (const name of ["grid", "rooms", "route", "leaders", "objects", "robot", "badges", "labels", "scale", "tip"]) {
    layers[name] = svg("g", { id: name }, floor);
  }
  const step = scaleStep();
  drawGrid(layers.grid, step);

  for (const [room, outline] of geometry.outlines) {
    const pixels = outline.map(([x, y]) => toPx(x, y));
    const shape = svg("polygon", { class: "room", "data-id": room.id, points: pixels.map((p) => p.join(",")).join(" ") }, layers.rooms);
    svg("title", {}, shape).textContent = geometry.names.get(room.id);
  }

  const placer = new Placer(w, h);
  placer.take(drawScale(layers.scale, step)); // names never go under the scale bar
  const onScreen = (px, py) => px >= -MARKER_R && py >= -MARKER_R && px <= w + MARKER_R && py <= h + MARKER_R;
  const marks = objectStates();
  const visible = [];
  for (const o of state.map.objects) {
    const [px, py] = toPx(o.position.x, o.position.y);
    if (!onScreen(px, py)) continue;
    const classes = ["object", ...(marks.get(o.id) || [])];
    const group = svg("g", { class: classes.join(" "), "data-id": o.id }, layers.objects);
    const [groupName, colour] = kindGroup(o.type);
    svg("circle", { cx: px, cy: py, r: MARKER_R, fill: colour, "data-group": groupName }, group);
    const details = (o.properties || []).map((p) => `${p.name}: ${p.value}`).join(", ");
    const room = geometry.names.get(geometry.roomOf.get(o.id)) || "no room";
    svg("title", {}, group).textContent = `${kindName(o.type)} (${o.id}, ${room}${details ? `; ${details}` : ""})`;
    group.addEventListener("mouseenter", () => setHot(o.id));
    group.addEventListener("mouseleave", () => setHot(""));
    placer.take({ x: px - MARKER_R - 1, y: py - MARKER_R - 1, w: 2 * MARKER_R + 2, h: 2 * MARKER_R + 2 });
    visible.push({ o, px, py, marks: marks.get(o.id) || new Set() });
  }

  const [rx, ry] = toPx(state.start.x, state.start.y);
  const robot = svg("g", { id: "robot", "data-id": "start" }, layers.robot);
  svg("rect", { class: "robot", x: rx - 7, y: ry - 7, width: 14, height: 14, transform: `rotate(45 ${rx} ${ry})` }, robot);
  svg("title", {}, robot).textContent = `Robot start (${state.start.x.toFixed(2)}, ${state.start.y.toFixed(2)})`;
  placer.take({ x: rx - 11, y: ry - 11, w: 22, h: 22 });

  const stops = drawRoute(layers, placer);
  for (const text of ["robot start", "start"]) { // the start is always named
    const startLabel = measure(layers.labels, text, { class: "label robot-label" });
    if (placeAround(startLabel, rx + 4, ry, placer, [0, 12, 28, 48, 72], layers.leaders)) break;
    startLabel.node.remove();
  }

  const hiddenRooms = drawRoomNames(layers.labels, placer);
  const priority = (v) => (stops.has(v.o.id) ? 0 : v.marks.size > 0 ? 1 : 2);
  visible.sort((a, b) => priority(a) - priority(b));
  let hidden = 0;
  for (const v of visible) {
    const label = measure(layers.labels, kindName(v.o.type), { class: ["label", "object-label", ...v.marks].join(" "), "data-id": v.o.id });
    if (!placeAround(label, v.px, v.py, placer, [0, 10, 22], layers.leaders)) {
      label.node.remove();
      v.marks.add("unlabelled");
      layers.objects.querySelector(`.object[data-id="${CSS.escape(v.o.id)}"]`).classList.add("unlabelled");
      hidden += 1;
    }
  }
  $("hidden-names").textContent = hidden || hiddenRooms
    ? `${hidden} object name${hidden === 1 ? "" : "s"}${hiddenRooms ? ` and ${hiddenRooms} room name${hiddenRooms === 1 ? "" : "s"}` : ""} hidden to keep labels apart: zoom in, or hover a dot (dots without a name have a white centre).`
    : "";
  applyHot();
}

function placeAround(label, px, py, placer, distances, leaders) {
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

function drawRoomNames(layer, placer) {
  // Each name goes inside its room: the largest size that fits, nearest the room's centre, on
  // one line or two; a room too small at this zoom keeps its name in the outline's tooltip.
  let hidden = 0;
  for (const [room, outline] of state.geometry.outlines) {
    const pixels = outline.map(([x, y]) => toPx(x, y));
    const name = state.geometry.names.get(room.id);
    const words = name.split(" ");
    const forms = [[name]];
    if (words.length > 1) {
      const cut = Math.ceil(words.length / 2);
      forms.push([words.slice(0, cut).join(" "), words.slice(cut).join(" ")]);
    }
    const [cx, cy] = centroid(pixels);
    const xs = pixels.map((p) => p[0]);
    const ys = pixels.map((p) => p[1]);
    const spots = [[cx, cy]];
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    for (let i = 1; i < 10; i += 1) for (let j = 1; j < 10; j += 1) spots.push([x0 + ((x1 - x0) * i) / 10, y0 + ((y1 - y0) * j) / 10]);
    spots.sort((a, b) => Math.hypot(a[0] - cx, a[1] - cy) - Math.hypot(b[0] - cx, b[1] - cy));
    let placed = false;
    for (const size of ["l", "m", "s"]) {
      for (const form of forms) {
        const label = measure(layer, form, { class: `label room-label room-${size}`, "data-room": room.id });
        for (const [sx, sy] of spots) {
          const box = { x: sx - label.w / 2 - 2, y: sy - label.h / 2 - 1, w: label.w + 4, h: label.h + 2 };
          const corners = [[box.x, box.y], [box.x + box.w, box.y], [box.x, box.y + box.h], [box.x + box.w, box.y + box.h]];
          if (!corners.every((c) => inside(c, pixels)) || !placer.free(box)) continue;
          placer.take(box);
          placeText(label, box.x + 2, box.y + 1);
          placed = true;
          break;
        }
        if (placed) break;
        label.node.remove();
      }
      if (placed) break;
    }
    const seen = cx >= 0 && cy >= 0 && cx <= state.size.w && cy <= state.size.h;
    if (!placed && seen) hidden += 1;
  }
  return hidden;
}

function stopOrders(plan) {
  const orders = new Map();
  plan.forEach((id, i) => {
    if (!orders.has(id)) orders.set(id, []);
    orders.get(id).push(i + 1);
  });
  return orders;
}

function drawRoute(layers, placer) {
  const result = state.result;
  const orders = stopOrders(result ? result.plan : []);
  if (orders.size === 0) return orders;
  const objects = state.geometry.objectsById;
  const points = [toPx(state.start.x, state.start.y), ...result.plan.map((id) => objects.get(id)).filter(Boolean).map((o) => toPx(o.position.x, o.position.y))];
  const used = new Map();
  for (let i = 1; i < points.length; i += 1) {
    const [ax, ay] = points[i - 1];
    const [bx, by] = points[i];
    const length = Math.hypot(bx - ax, by - ay);
    if (length < 1) continue;
    // A leg drawn again (A to B, then B to A) bends to the other side, so each one shows.
    const key = [points[i - 1].join(), points[i].join()].sort().join("|");
    const count = used.get(key) || 0;
    used.set(key, count + 1);
    const bend = count === 0 ? 0 : (count % 2 === 1 ? 1 : -1) * 22 * Math.ceil(count / 2);
    const [nx, ny] = [-(by - ay) / length, (bx - ax) / length];
    const direction = Math.sign(bx - ax || by - ay) || 1;
    const [qx, qy] = [(ax + bx) / 2 + nx * bend * direction, (ay + by) / 2 + ny * bend * direction];
    const [tx, ty] = [bx - qx, by - qy];
    const tl = Math.hypot(tx, ty) || 1;
    const trim = MARKER_R + 5;
    const [ex, ey] = [bx - (tx / tl) * trim, by - (ty / tl) * trim];
    svg("path", { class: "leg", "data-leg": i, d: `M${ax},${ay} Q${qx},${qy} ${ex},${ey}`, "marker-end": "url(#arrow)" }, layers.route);
  }
  for (const [id, numbers] of orders) {
    const o = objects.get(id);
    if (!o) continue;
    const [px, py] = toPx(o.position.x, o.position.y);
    const group = svg("g", { class: "badge", "data-id": id, "data-orders": numbers.join(",") }, layers.badges);
    const text = measure(group, numbers.join(", "), { class: "badge-text" });
    const bw = Math.max(text.w + 10, 20);
    const bh = 20;
    let spot = null;
    const spots = [[0, -1], [1, -1], [-1, -1], [1, 0], [-1, 0], [0, 1], [1, 1], [-1, 1]];
    for (const d of [4, 14, 28, 48, 72]) {
      for (const [sx, sy] of spots) {
        const r = MARKER_R + d;
        const box = { x: px + sx * r - (sx < 0 ? bw : sx === 0 ? bw / 2 : 0), y: py + sy * r - (sy < 0 ? bh : sy === 0 ? bh / 2 : 0), w: bw, h: bh };
        if (placer.free(box)) { spot = box; break; }
      }
      if (spot) break;
    }
    spot = spot || { x: px + MARKER_R + 4, y: py - bh - MARKER_R, w: bw, h: bh };
    placer.take(spot);
    if (Math.hypot(spot.x + bw / 2 - px, spot.y + bh / 2 - py) > MARKER_R + bh) leader(layers.leaders, px, py, spot, "leader route-leader");
    svg("rect", { x: spot.x, y: spot.y, width: bw, height: bh, rx: bh / 2 }, group).dataset.box = "1";
    group.insertBefore(group.lastChild, text.node);
    placeText(text, spot.x + (bw - text.w) / 2, spot.y + (bh - text.h) / 2);
    delete text.node.dataset.box; // the badge's rect is its box
    svg("title", {}, group).textContent = `${id}: stop ${numbers.join(" and ")}`;
    group.addEventListener("mouseenter", () => setHot(id));
    group.addEventListener("mouseleave", () => setHot(""));
  }
  return orders;
}

function scaleStep() {
  // The scale bar's length: a round number of metres between about 60 and 150 pixels.
  for (const metres of [0.25, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500]) if (metres * state.view.k >= 60) return metres;
  return 1000;
}

function drawGrid(layer, step) {
  const { w, h } = state.size;
  const first = fromPx(0, 0);
  const last = fromPx(w, h);
  for (let x = Math.ceil(first.x / step) * step; x <= last.x; x += step) {
    const [px] = toPx(x, 0);
    svg("line", { class: "grid", x1: px, y1: 0, x2: px, y2: h }, layer);
  }
  for (let y = Math.ceil(last.y / step) * step; y <= first.y; y += step) {
    const [, py] = toPx(0, y);
    svg("line", { class: "grid", x1: 0, y1: py, x2: w, y2: py }, layer);
  }
}

function drawScale(layer, step) {
  const length = step * state.view.k;
  const x = 12;
  const y = state.size.h - 14;
  const box = { x: x - 6, y: y - 20, w: length + 12, h: 28 };
  svg("rect", { class: "scale-back", x: box.x, y: box.y, width: box.w, height: box.h, rx: 3 }, layer);
  svg("path", { class: "scale-bar", d: `M${x},${y - 5} V${y} H${x + length} V${y - 5}` }, layer);
  const text = svg("text", { class: "scale-text", x: x + length / 2, y: y - 8 }, layer);
  text.textContent = `${step} m (grid ${step} m)`;
  return box;
}

function drawLegend() {
  const legend = $("legend");
  legend.replaceChildren();
  const present = new Map();
  for (const o of state.map.objects) {
    const [name, colour] = kindGroup(o.type);
    present.set(name, colour);
  }
  const item = (symbol, text) => {
    const li = html("li", {}, undefined, legend);
    const swatch = html("span", { class: `symbol ${symbol}`, "aria-hidden": "true" }, undefined, li);
    html("span", {}, text, li);
    return swatch;
  };
  for (const [name, colour] of present) item("kind", name).style.background = colour;
  item("robot-symbol", "robot start (click the plan to move it)");
  item("badge-symbol", "stop number; \"1, 3\": visited twice").textContent = "1";
  item("arrow-symbol", "visiting order (straight lines, not the driven path)");
  item("ring candidate-ring", "a candidate to choose from");
  item("ring conflict-ring", "exists, but not as asked");
  item("ring suggested-ring", "the nearest thing that exists");
  item("ring unlabelled-ring", "name hidden at this zoom");
}

// ---- highlighting: the map, the plan list, the candidates and the findings follow one id ------

function setHot(id) {
  state.hot = id;
  applyHot();
}

function applyHot() {
  for (const node of document.querySelectorAll(".hot")) node.classList.remove("hot");
  if (!state.hot || !state.geometry) {
    $("tip").replaceChildren();
    return;
  }
  const id = CSS.escape(state.hot);
  for (const node of document.querySelectorAll(`[data-id="${id}"]`)) node.classList.add("hot");
  const tip = $("tip");
  tip.replaceChildren();
  const object = state.geometry.objectsById.get(state.hot);
  const group = document.querySelector(`#objects .object[data-id="${id}"]`);
  if (object && group && group.classList.contains("unlabelled")) {
    const [px, py] = toPx(object.position.x, object.position.y);
    const label = measure(tip, kindName(object.type), { class: "tip-text" });
    placeText(label, Math.min(px + MARKER_R + 4, state.size.w - label.w - 2), Math.max(py - label.h - MARKER_R, 2));
    delete label.node.dataset.box; // a passing tooltip, drawn over everything
  }
}

function hoverable(node, id) {
  node.dataset.id = id;
  node.addEventListener("mouseenter", () => setHot(id));
  node.addEventListener("mouseleave", () => setHot(""));
  node.addEventListener("focus", () => setHot(id));
  node.addEventListener("blur", () => setHot(""));
}

// ---- the result --------------------------------------------------------------------------------

function findingsOf(result) {
  // The findings arrive as the explanation's list; a server without it sends only flag texts.
  if (result.explanation) return result.explanation.findings;
  return result.risk.flags.map((text) => ({ kind: "note", mention: null, text, objects: [], suggestion: null, suggested: [] }));
}

function describeObject(id) {
  const object = state.geometry.objectsById.get(id);
  if (!object) return id;
  const room = state.geometry.names.get(state.geometry.roomOf.get(id));
  return `${kindName(object.type)} (${id})${room ? ` in ${room}` : ""}`;
}

function renderBars(result) {
  const bars = $("bars");
  bars.replaceChildren();
  const explanation = result.explanation;
  const decided = explanation ? explanation.checks[explanation.checks.length - 1].score : "";
  for (const [score, title] of SCORES) {
    const value = Number(result.risk[score]);
    const row = html("div", { class: `bar${score === "overall" ? " overall" : ""}${score === decided ? " decided" : ""}`, "data-score": score, "data-value": String(value) }, undefined, bars);
    html("span", { class: "name" }, title, row);
    const meter = html("span", { class: "meter" }, undefined, row);
    const track = html("span", { class: "track" }, undefined, meter);
    html("span", { class: "fill" }, undefined, track).style.width = `${value * 100}%`;
    for (const mark of explanation ? explanation.marks[score] || [] : []) {
      const tick = html("span", { class: "mark", "data-threshold": mark.threshold, title: `${mark.symbol} = ${mark.value.toFixed(2)}` }, undefined, meter);
      tick.style.left = `${mark.value * 100}%`;
      html("span", { class: "mark-label" }, `${mark.symbol} ${mark.value.toFixed(2)}`, tick);
    }
    html("span", { class: "value" }, value.toFixed(2), row);
  }
}

function renderFindings(result) {
  const list = $("findings");
  list.replaceChildren();
  const findings = findingsOf(result);
  $("findings-title").hidden = findings.length === 0;
  const kindWords = { ambiguity: "ambiguous", hallucination: "missing", semantic_conflict: "conflict", refused: "refused", note: "note" };
  for (const finding of findings) {
    const li = html("li", { class: `finding ${finding.kind}` }, undefined, list);
    html("span", { class: "tag" }, kindWords[finding.kind] || finding.kind, li);
    if (finding.mention) html("q", { class: "mention" }, finding.mention, li);
    html("span", { class: "evidence" }, finding.text, li);
    if (finding.suggestion) html("span", { class: "suggestion" }, `No "${finding.mention}" here; ${finding.suggestion}.`, li);
    const ids = [...finding.objects, ...(finding.suggested || [])];
    if (ids.length) {
      const chips = html("span", { class: "chips" }, undefined, li);
      for (const id of ids) hoverable(html("button", { type: "button", class: "chip" }, id, chips), id);
    }
  }
}

function renderDialogue() {
  const list = $("dialogue");
  list.replaceChildren();
  list.hidden = state.turns.length === 0;
  if (state.turns.length === 0) return;
  html("li", { class: "said" }, `You: ${state.instruction}`, list);
  for (const turn of state.turns) {
    const question = html("li", { class: "question" }, undefined, list);
    html("span", {}, turn.question, question);
    const r = turn.risk;
    html("span", { class: "turn-scores" }, `${turn.rule} (scores then: ambiguity ${r.ambiguity.toFixed(2)}, hallucination ${r.hallucination.toFixed(2)}, conflict ${r.semantic_conflict.toFixed(2)}, R ${r.overall.toFixed(2)})`, question);
    html("li", { class: `reply${turn.unmatched ? " unmatched" : ""}` }, turn.unmatched ? `You: ${turn.answer} (matched none of them)` : `You: ${turn.answer}`, list);
  }
}

function showResult(result) {
  state.result = result;
  $("result").hidden = false;
  const decision = $("decision");
  decision.textContent = result.decision;
  decision.className = `decision ${result.decision}`;
  const explanation = result.explanation;
  $("rule").textContent = explanation ? `Decided by: ${explanation.rule}` : "";
  const before = explanation ? explanation.checks.slice(0, -1).map((c) => c.text) : [];
  $("checks").textContent = before.length ? `Checked first: ${before.join(" · ")}` : "";
  renderBars(result);
  $("answer").textContent = result.answer;
  const routeList = $("route-list");
  routeList.replaceChildren();
  result.plan.forEach((id, i) => {
    const item = html("li", { tabindex: 0 }, undefined, routeList);
    html("span", { class: "order" }, String(i + 1), item);
    html("span", {}, describeObject(id), item);
    hoverable(item, id);
  });
  const clarify = result.decision === "clarify";
  $("clarify").hidden = !clarify;
  const buttons = $("candidates");
  buttons.replaceChildren();
  const choices = explanation && explanation.choices.length
    ? explanation.choices
    : (result.candidates || []).map((c) => ({ id: c.id, label: `${c.description} · ${c.distance.toFixed(1)} m` }));
  for (const choice of clarify ? choices : []) {
    const button = html("button", { type: "button", class: "choice" }, undefined, buttons);
    html("span", { class: "choice-id" }, choice.id, button);
    html("span", { class: "choice-label" }, choice.label, button);
    hoverable(button, choice.id);
    button.addEventListener("click", () => answer(choice.id));
  }
  renderFindings(result);
  renderDialogue();
  render();
}

function clearResult() {
  state.result = null;
  state.turns = [];
  state.answers = [];
  $("result").hidden = true;
  $("dialogue").hidden = true;
  $("reply-note").hidden = true;
}

// ---- talking to the gate -------------------------------------------------------------------------

async function ask() {
  if (!state.map) {
    showError("Connect first: enter the API token and press Connect.");
    return;
  }
  const send = $("send");
  send.disabled = true;
  showError("");
  showNotice("");
  const previous = state.result;
  try {
    const body = { instruction: state.instruction, start: state.start, answers: state.answers };
    const { payload } = await call("POST", "/v1/plan", body);
    if (await mapChanged(payload.map_version)) return;
    const answered = state.answers.length > 0 && previous && previous.decision === "clarify";
    if (answered) {
      const unmatched = payload.decision === "clarify" && sameCandidates(previous, payload);
      const text = state.answers[state.answers.length - 1];
      state.turns.push({ question: previous.answer, answer: text, rule: previous.explanation ? previous.explanation.rule : previous.decision, risk: previous.risk, unmatched });
      if (unmatched) state.answers = state.answers.slice(0, -1); // it narrowed nothing: do not send it again
      const note = $("reply-note");
      note.textContent = unmatched ? `"${text}" matched none of the candidates: choose one below, or say it another way.` : "";
      note.hidden = !unmatched;
    }
    showResult(payload);
  } catch (error) {
    showError(error.message);
  } finally {
    send.disabled = false;
  }
}

function sameCandidates(before, after) {
  const ids = (r) => (r.candidates || []).map((c) => c.id).join(" ");
  return ids(before) === ids(after);
}

function answer(text) {
  state.answers = [...state.answers, text];
  ask();
}

function cancel() {
  clearResult();
  showNotice("Cancelled: nothing was executed. Type a new instruction.");
  render();
  $("instruction").focus();
}

async function fetchMap() {
  const { payload, text, headers } = await call("GET", "/v1/map");
  const header = headers.get("X-Map-Version") || headers.get("ETag");
  const version = payload && payload.map_version !== undefined ? payload.map_version : header ? header.replace(/^W\/|"/g, "") : null;
  return { map: payload, fingerprint: fingerprintOf(text), version };
}

function useMap(fetched) {
  state.map = fetched.map;
  state.fingerprint = fetched.fingerprint;
  state.mapVersion = fetched.version;
  state.geometry = prepareMap(fetched.map);
  if (!state.start) state.start = fetched.map.start ? { x: fetched.map.start.x, y: fetched.map.start.y } : { x: 0, y: 0 };
  fit();
  drawLegend();
  showVersion();
  updateStartText();
  render();
}

function showVersion() {
  const label = state.mapVersion !== null && state.mapVersion !== undefined ? `map v${state.mapVersion}` : `map #${state.fingerprint.slice(0, 6)}`;
  $("map-version").textContent = state.map ? `${label} · ${state.map.rooms.length} rooms, ${state.map.objects.length} objects` : "";
}

async function mapChanged(version) {
  // A result is for the map in service when it was made; if that is not the map drawn here,
  // reload the map and drop the result rather than show it over the wrong plan.
  if (version !== undefined && version !== null && String(version) === String(state.mapVersion)) return false;
  const fetched = await fetchMap();
  const same = fetched.fingerprint === state.fingerprint;
  if (same) {
    if (version !== undefined && version !== null) state.mapVersion = version;
    else if (fetched.version !== null) state.mapVersion = fetched.version;
    showVersion();
    return false;
  }
  const before = state.mapVersion !== null && state.mapVersion !== undefined ? `v${state.mapVersion}` : `#${state.fingerprint.slice(0, 6)}`;
  state.start = null;
  clearResult();
  useMap(fetched);
  if (version !== undefined && version !== null) state.mapVersion = version;
  showVersion();
  const after = state.mapVersion !== null && state.mapVersion !== undefined ? `v${state.mapVersion}` : `#${state.fingerprint.slice(0, 6)}`;
  showNotice(`The map in service changed (${before} → ${after}): the plan now shows the new map, and the result, made for it, was dropped. Send the instruction again.`);
  return true;
}

async function connect(quiet) {
  state.token = $("token").value.trim();
  try {
    const fetched = await fetchMap();
    state.start = null;
    clearResult();
    showError("");
    useMap(fetched);
    setStatus("Connected.", "ok");
  } catch (error) {
    state.map = null;
    state.geometry = null;
    clearResult();
    $("floor").replaceChildren();
    $("legend").replaceChildren();
    $("map-version").textContent = "";
    $("hidden-names").textContent = "";
    if (quiet && error instanceof HttpError && error.status === 401) {
      setStatus("Not connected: enter the API token and press Connect.", "");
    } else if (error instanceof HttpError && error.status === 401) {
      setStatus("Not connected: the server refused this token.", "bad");
    } else {
      setStatus(`Not connected (${error.message}).`, "bad");
    }
  }
}

function updateStartText() {
  $("start-input").value = `${state.start.x.toFixed(2)}, ${state.start.y.toFixed(2)}`;
}

function moveStart(spot) {
  state.start = { x: Math.round(spot.x * 100) / 100, y: Math.round(spot.y * 100) / 100 };
  updateStartText();
  clearResult();
  render();
}

function pointerPosition(event) {
  const floor = $("floor");
  const point = floor.createSVGPoint();
  point.x = event.clientX;
  point.y = event.clientY;
  const local = point.matrixTransform(floor.getScreenCTM().inverse());
  return [local.x, local.y];
}

function wireFloor() {
  const floor = $("floor");
  let press = null;
  floor.addEventListener("pointerdown", (event) => {
    if (!state.map) return;
    press = { x: event.clientX, y: event.clientY, moved: false, last: pointerPosition(event) };
    floor.setPointerCapture(event.pointerId);
  });
  floor.addEventListener("pointermove", (event) => {
    if (state.map) {
      const spot = fromPx(...pointerPosition(event));
      $("pointer").textContent = `x ${spot.x.toFixed(1)} m, y ${spot.y.toFixed(1)} m`;
    }
    if (!press) return;
    if (Math.hypot(event.clientX - press.x, event.clientY - press.y) > DRAG_PIXELS) press.moved = true;
    if (press.moved) {
      const now = pointerPosition(event);
      pan(now[0] - press.last[0], now[1] - press.last[1]);
      press.last = now;
    }
  });
  floor.addEventListener("pointerup", (event) => {
    if (press && !press.moved && state.map) moveStart(fromPx(...pointerPosition(event)));
    press = null;
  });
  floor.addEventListener("wheel", (event) => {
    if (!state.map) return;
    event.preventDefault();
    const [px, py] = pointerPosition(event);
    zoomAt(event.deltaY < 0 ? ZOOM_STEP : 1 / ZOOM_STEP, px, py);
  }, { passive: false });
  floor.addEventListener("keydown", (event) => {
    if (!state.map) return;
    const moves = { ArrowLeft: [60, 0], ArrowRight: [-60, 0], ArrowUp: [0, 60], ArrowDown: [0, -60] };
    if (moves[event.key]) pan(...moves[event.key]);
    else if (event.key === "+" || event.key === "=") zoomAt(ZOOM_STEP, state.size.w / 2, state.size.h / 2);
    else if (event.key === "-") zoomAt(1 / ZOOM_STEP, state.size.w / 2, state.size.h / 2);
    else if (event.key === "0") { fit(); render(); }
    else return;
    event.preventDefault();
  });
}

document.addEventListener("DOMContentLoaded", () => {
  $("token-form").addEventListener("submit", (event) => { event.preventDefault(); connect(false); });
  $("ask-form").addEventListener("submit", (event) => {
    event.preventDefault();
    state.instruction = $("instruction").value.trim();
    clearResult();
    if (state.instruction) ask();
  });
  $("reply-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const text = $("reply").value.trim();
    $("reply").value = "";
    if (text) answer(text);
  });
  $("cancel").addEventListener("click", cancel);
  $("start-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const parts = $("start-input").value.split(/[,\s]+/).filter(Boolean).map(Number);
    if (!state.map || parts.length !== 2 || !parts.every(Number.isFinite)) {
      showError("Start: type two numbers, x and y in metres, e.g. 2.5, 4");
      return;
    }
    showError("");
    moveStart({ x: parts[0], y: parts[1] });
  });
  $("zoom-in").addEventListener("click", () => state.map && zoomAt(ZOOM_STEP, state.size.w / 2, state.size.h / 2));
  $("zoom-out").addEventListener("click", () => state.map && zoomAt(1 / ZOOM_STEP, state.size.w / 2, state.size.h / 2));
  $("zoom-fit").addEventListener("click", () => { if (state.map) { fit(); render(); } });
  let resizing = 0;
  window.addEventListener("resize", () => {
    clearTimeout(resizing);
    resizing = setTimeout(() => { if (state.map) { fit(); render(); } }, 150);
  });
  wireFloor();
  $("legend-box").open = window.matchMedia("(min-width: 52rem)").matches; // folded on a phone
  connect(true); // works at once on a server started with --insecure-local; else waits quietly
});
