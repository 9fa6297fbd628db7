// The floor plan: geometry, the view (pan and zoom), drawing rooms, objects, the route and the
// legend, and the highlight that the map, the plan list and the candidates share.

import { MARKER_R, Placer, leader, measure, placeAround, placeText } from "./labels.js";
import { $, findingsOf, html, kindName, state, svg } from "./state.js";

const FIT_PAD = 24; // screen pixels around the home when it is fitted

export const ZOOM_STEP = 1.4;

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

function kindGroup(type) {
  const words = type.toLowerCase().split(/[_\s\-]+/).filter(Boolean).reverse();
  for (const word of words) {
    const found = KIND_WORDS.get(word) || KIND_WORDS.get(word.replace(/e?s$/, ""));
    if (found) return found;
  }
  return OTHER_KIND;
}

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

export function prepareMap(map) {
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

export function fit() {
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

export function zoomAt(factor, px, py) {
  const anchor = fromPx(px, py);
  const k = Math.min(Math.max(state.view.k * factor, state.fitK * 0.5), state.fitK * MAX_ZOOM);
  state.view = { k, x0: anchor.x - px / k, y1: anchor.y + py / k };
  render();
}

function pan(dx, dy) {
  state.view = { ...state.view, x0: state.view.x0 - dx / state.view.k, y1: state.view.y1 + dy / state.view.k };
  render();
}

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

export function render() {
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

export function drawLegend() {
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

export function hoverable(node, id) {
  node.dataset.id = id;
  node.addEventListener("mouseenter", () => setHot(id));
  node.addEventListener("mouseleave", () => setHot(""));
  node.addEventListener("focus", () => setHot(id));
  node.addEventListener("blur", () => setHot(""));
}

function pointerPosition(event) {
  const floor = $("floor");
  const point = floor.createSVGPoint();
  point.x = event.clientX;
  point.y = event.clientY;
  const local = point.matrixTransform(floor.getScreenCTM().inverse());
  return [local.x, local.y];
}

export function wireFloor(onClick) {
  // A press that hardly moves is a click on a spot (onClick gets it in map metres); else a pan.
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
    if (press && !press.moved && state.map) onClick(fromPx(...pointerPosition(event)));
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
