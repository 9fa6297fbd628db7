// The trustnav try-it page: draws the map in service, sends instructions, shows the decision and
// why. Plain DOM and SVG, no libraries; the token stays in this page's memory only.

import { ZOOM_STEP, drawLegend, fit, hoverable, prepareMap, render, wireFloor, zoomAt } from "./floorplan.js";
import { $, findingsOf, html, kindName, state } from "./state.js";

const SCORES = [
  ["ambiguity", "Ambiguity"],
  ["hallucination", "Hallucination"],
  ["semantic_conflict", "Semantic conflict"],
  ["overall", "Overall risk R"],
];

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
  wireFloor(moveStart);
  $("legend-box").open = window.matchMedia("(min-width: 52rem)").matches; // folded on a phone
  connect(true); // works at once on a server started with --insecure-local; else waits quietly
});
