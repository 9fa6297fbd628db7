// The trustnav try-it page: draws the map in service, sends instructions, shows the decision.
// Plain DOM and SVG, no libraries; the token stays in this page's memory only.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const SCALE = 60; // pixels per map metre
const PAD = 0.6; // metres of margin around the home
const LABEL_ROOM = 1.6; // extra metres on the right, where the labels of the last objects go

const state = {
  token: "",
  map: null,
  start: null, // {x, y} in map metres
  instruction: "",
  answers: [],
  toPixels: null,
  fromPixels: null,
};

const $ = (id) => document.getElementById(id);

function svg(tag, attributes, parent) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
  if (parent) parent.appendChild(node);
  return node;
}

async function call(method, path, body) {
  const headers = { Accept: "application/json" };
  if (state.token) headers.Authorization = `Bearer ${state.token}`;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(path, {
    method,
    headers,
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  let payload = null;
  try {
    payload = await response.json();
  } catch {
    payload = null;
  }
  if (!response.ok) {
    const detail = payload && typeof payload.detail === "string" ? payload.detail : response.statusText;
    throw new Error(`${response.status}: ${detail}`);
  }
  return payload;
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

// ---- the floor plan -------------------------------------------------------------------------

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
  // The area centroid of a simple polygon, where its name is least likely to hit a wall.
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

function drawMap() {
  const map = state.map;
  const floor = $("floor");
  floor.replaceChildren();
  const objectsById = new Map(map.objects.map((o) => [o.id, o]));
  const outlines = map.rooms.map((room) => [room, roomOutline(room, objectsById)]);
  const xs = [state.start.x];
  const ys = [state.start.y];
  for (const [, outline] of outlines) for (const [x, y] of outline || []) { xs.push(x); ys.push(y); }
  for (const o of map.objects) { xs.push(o.position.x); ys.push(o.position.y); }
  const minX = Math.min(...xs) - PAD;
  const maxX = Math.max(...xs) + LABEL_ROOM;
  const minY = Math.min(...ys) - PAD;
  const maxY = Math.max(...ys) + PAD;
  state.toPixels = (x, y) => [(x - minX) * SCALE, (maxY - y) * SCALE]; // map y grows upwards
  state.fromPixels = (px, py) => ({ x: px / SCALE + minX, y: maxY - py / SCALE });
  floor.setAttribute("viewBox", `0 0 ${(maxX - minX) * SCALE} ${(maxY - minY) * SCALE}`);

  const names = roomNames(map.rooms);
  const roomLayer = svg("g", { id: "rooms" }, floor);
  for (const [room, outline] of outlines) {
    if (!outline) continue;
    const pixels = outline.map(([x, y]) => state.toPixels(x, y));
    const shape = svg("polygon", { class: "room", "data-id": room.id, points: pixels.map((p) => p.join(",")).join(" ") }, roomLayer);
    svg("title", {}, shape).textContent = names.get(room.id);
    const [cx, cy] = centroid(pixels);
    svg("text", { class: "room-label", x: cx, y: cy }, roomLayer).textContent = names.get(room.id);
  }
  const objectLayer = svg("g", { id: "objects" }, floor);
  for (const o of map.objects) {
    const [px, py] = state.toPixels(o.position.x, o.position.y);
    const group = svg("g", { class: "object", "data-id": o.id }, objectLayer);
    svg("circle", { cx: px, cy: py, r: 5 }, group);
    svg("text", { x: px + 7, y: py + 3 }, group).textContent = o.type.replace(/_/g, " ");
    const details = (o.properties || []).map((p) => `${p.name}: ${p.value}`).join(", ");
    svg("title", {}, group).textContent = details ? `${o.id} (${details})` : o.id;
  }
  const [rx, ry] = state.toPixels(state.start.x, state.start.y);
  const robot = svg("g", { id: "robot" }, floor);
  svg("circle", { class: "robot", cx: rx, cy: ry, r: 9 }, robot);
  svg("text", { class: "robot-label", x: rx + 11, y: ry - 9 }, robot).textContent = "robot";
  svg("g", { id: "route" }, floor); // last, so a stop is never hidden under the robot
  $("start-text").textContent = `Start: (${state.start.x.toFixed(2)}, ${state.start.y.toFixed(2)})`;
}

function drawRoute(plan, candidateIds) {
  const objectsById = new Map(state.map.objects.map((o) => [o.id, o]));
  for (const node of document.querySelectorAll("#objects .object")) {
    node.classList.toggle("on-route", plan.includes(node.dataset.id));
    node.classList.toggle("candidate", candidateIds.includes(node.dataset.id));
  }
  const layer = $("route");
  layer.replaceChildren();
  const stops = plan.map((id) => objectsById.get(id)).filter(Boolean);
  if (stops.length === 0) return;
  const points = [state.toPixels(state.start.x, state.start.y), ...stops.map((o) => state.toPixels(o.position.x, o.position.y))];
  svg("polyline", { class: "route-line", points: points.map((p) => p.join(",")).join(" ") }, layer);
  stops.forEach((o, i) => {
    const [px, py] = state.toPixels(o.position.x, o.position.y);
    const stop = svg("g", { class: "stop", "data-id": o.id, "data-order": i + 1 }, layer);
    svg("circle", { cx: px, cy: py, r: 10 }, stop);
    svg("text", { x: px, y: py }, stop).textContent = String(i + 1);
  });
}

function describeObject(id) {
  const object = state.map.objects.find((o) => o.id === id);
  if (!object) return id;
  const room = state.map.rooms.find((r) => r.objects.includes(id));
  const where = room ? ` in ${roomNames(state.map.rooms).get(room.id)}` : "";
  return `${id}: ${object.type.replace(/_/g, " ")}${where}`;
}

// ---- the gate -------------------------------------------------------------------------------

function showResult(result) {
  $("result").hidden = false;
  const decision = $("decision");
  decision.textContent = result.decision;
  decision.className = `decision ${result.decision}`;
  for (const bar of document.querySelectorAll("#bars .bar")) {
    const value = Number(result.risk[bar.dataset.score]);
    bar.dataset.value = String(value);
    bar.querySelector(".fill").style.width = `${Math.round(value * 100)}%`;
    bar.querySelector(".value").textContent = value.toFixed(2);
  }
  $("answer").textContent = result.answer;
  const routeList = $("route-list");
  routeList.replaceChildren();
  for (const id of result.plan) {
    const item = document.createElement("li");
    item.textContent = describeObject(id);
    routeList.appendChild(item);
  }
  const candidates = result.decision === "clarify" ? result.candidates || [] : [];
  $("clarify").hidden = result.decision !== "clarify";
  const buttons = $("candidates");
  buttons.replaceChildren();
  for (const candidate of candidates) {
    const button = document.createElement("button");
    button.type = "button";
    button.dataset.id = candidate.id;
    button.textContent = `${candidate.description} · ${candidate.distance.toFixed(1)} m`;
    button.addEventListener("click", () => answer(candidate.id));
    buttons.appendChild(button);
  }
  const flags = $("flags");
  flags.replaceChildren();
  for (const flag of result.risk.flags) {
    const item = document.createElement("li");
    item.textContent = flag;
    flags.appendChild(item);
  }
  drawRoute(result.plan, candidates.map((c) => c.id));
}

async function ask() {
  if (!state.map) {
    showError("Connect first: enter the API token.");
    return;
  }
  const send = $("send");
  send.disabled = true;
  showError("");
  try {
    const body = { instruction: state.instruction, start: state.start, answers: state.answers };
    showResult(await call("POST", "/v1/plan", body));
  } catch (error) {
    showError(error.message);
  } finally {
    send.disabled = false;
  }
}

function answer(text) {
  state.answers = [...state.answers, text];
  ask();
}

async function connect() {
  state.token = $("token").value.trim();
  try {
    state.map = await call("GET", "/v1/map");
  } catch (error) {
    state.map = null;
    setStatus(`Not connected (${error.message}).`, "bad");
    return;
  }
  state.start = state.map.start ? { x: state.map.start.x, y: state.map.start.y } : { x: 0, y: 0 };
  drawMap();
  setStatus(`Connected: ${state.map.rooms.length} rooms, ${state.map.objects.length} objects.`, "ok");
}

function moveStart(event) {
  if (!state.map) return;
  const floor = $("floor");
  const point = floor.createSVGPoint();
  point.x = event.clientX;
  point.y = event.clientY;
  const local = point.matrixTransform(floor.getScreenCTM().inverse());
  const spot = state.fromPixels(local.x, local.y);
  state.start = { x: Math.round(spot.x * 100) / 100, y: Math.round(spot.y * 100) / 100 };
  drawMap();
  $("result").hidden = true;
}

document.addEventListener("DOMContentLoaded", () => {
  $("token-form").addEventListener("submit", (event) => { event.preventDefault(); connect(); });
  $("ask-form").addEventListener("submit", (event) => {
    event.preventDefault();
    state.instruction = $("instruction").value.trim();
    state.answers = [];
    if (state.instruction) ask();
  });
  $("reply-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const text = $("reply").value.trim();
    $("reply").value = "";
    if (text) answer(text);
  });
  $("floor").addEventListener("click", moveStart);
  connect(); // works at once on a server started with --insecure-local
});
