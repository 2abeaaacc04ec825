// The replay viewer. A replay (apps/common/replay.hpp) holds the arm's bodies in their link
// frames, frames of link poses and object poses over time, and events (messages and the
// tool paths of each planned request). Everything is drawn in table coordinates (metres).
// Two views of the same frame: the top view (SVG, below) and the 3D view (viewer3d.js, on
// three.js); the timeline controls drive whichever is shown.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
// view: "top" or "3d", the one asked for; picked: the one the user chose, if any; three:
// whether three.js is "loading", "ready" or "missing"; scene3d: the 3D view of the loaded
// replay, made the first time it is shown.
const state = { replay: null, frame: 0, playing: false, speed: 1, last: null,
                view: "top", picked: null, three: "loading", scene3d: null };
const $ = (id) => document.getElementById(id);

function element(name, attributes, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function colourOf(name) {
  if (name.startsWith("blue")) return "blue";
  if (name.startsWith("green")) return "green";
  return "other";
}

// A body (box or circle) placed by a planar pose [x, y, heading].
function drawBody(parent, body, pose, cls) {
  const [x, y, a] = pose;
  const g = element("g", { transform: `translate(${x} ${y}) rotate(${(a * 180) / Math.PI})`, class: cls }, parent);
  const [bx, by, ba] = body.origin;
  const inner = element("g", { transform: `translate(${bx} ${by}) rotate(${(ba * 180) / Math.PI})` }, g);
  if (body.shape === "box") {
    element("rect", { x: -body.size[0] / 2, y: -body.size[1] / 2, width: body.size[0], height: body.size[1] }, inner);
  } else {
    element("circle", { cx: 0, cy: 0, r: body.radius }, inner);
  }
}

function drawBoard(board) {
  const g = $("board");
  g.innerHTML = "";
  if (!board) return;
  g.setAttribute("class", "board");
  const { centre, pitch, angle } = board;
  const c = Math.cos(angle), s = Math.sin(angle);
  const at = (u, v) => [centre[0] + c * u - s * v, centre[1] + s * u + c * v];
  for (const k of [-1.5, -0.5, 0.5, 1.5]) {
    if (Math.abs(k) === 1.5) continue;  // the inner lines, as drawn on the real board
    for (const [a, b] of [[at(k * pitch, -1.5 * pitch), at(k * pitch, 1.5 * pitch)], [at(-1.5 * pitch, k * pitch), at(1.5 * pitch, k * pitch)]])
      element("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1] }, g);
  }
}

function eventAt(time) {
  let found = null;
  for (const e of state.replay.events) if (e.t <= time + 1e-9) found = e;
  return found;
}

function render() {
  const replay = state.replay;
  if (!replay) return;
  const frame = replay.frames[state.frame];
  const time = frame ? frame.t : 0;
  $("clock").textContent = `${time.toFixed(2)} s`;
  $("scrub").value = state.frame;
  document.body.dataset.frame = state.frame;
  document.body.dataset.time = time;

  const arm = $("arm");
  arm.innerHTML = "";
  replay.links.forEach((link, i) => {
    const pose = frame ? frame.links[i] : [0, 0, 0];
    for (const body of link.bodies) drawBody(arm, body, pose, i === 0 ? "link base" : "link");
  });

  const pieces = $("pieces");
  pieces.innerHTML = "";
  const seen = frame ? frame.objects : replay.objects.map((o) => ({ name: o.name, position: o.position, yaw: o.yaw }));
  for (const object of seen) {
    const described = replay.objects.find((o) => o.name === object.name) || { shape: "cylinder", radius: 0.0185 };
    const g = element("g", { class: `piece ${colourOf(object.name)}`, "data-name": object.name,
                             "data-x": object.position[0].toFixed(5), "data-y": object.position[1].toFixed(5) }, pieces);
    drawBody(g, { ...described, origin: [0, 0, 0] }, [object.position[0], object.position[1], object.yaw], "");
  }

  const paths = $("paths");
  paths.innerHTML = "";
  const event = eventAt(time);
  if (event) {
    $("message").textContent = event.message;
    $("message").dataset.ok = event.ok;
    for (const path of event.paths || [])
      element("polyline", { class: `path ${path.name}`, "data-object": path.object || "",
                            points: path.points.map((p) => p.join(",")).join(" ") }, paths);
    // The pieces a move pushed out of its way: an arrow from where each was to where it went.
    for (const r of event.relocations || []) {
      element("line", { class: "relocation", "data-object": r.object, x1: r.from[0], y1: r.from[1],
                        x2: r.to[0], y2: r.to[1] }, paths);
      if (r.restored)
        element("line", { class: "relocation back", "data-object": r.object, x1: r.to[0], y1: r.to[1],
                          x2: r.from[0], y2: r.from[1] }, paths);
    }
  }
  if (state.view === "3d" && state.scene3d) state.scene3d.update(frame, event);
}

// three.js is loaded from Debian's libjs-three, not from this repository (see index.html):
// from disk, its files under /usr/share/javascript; over http, the server's /javascript/
// (Debian's javascript-common alias); or the folder ?three= names. It is asked for at once, so
// that a page loaded headless has it before its load event, but only a 3D view needs it.
function loadThree() {
  const given = new URLSearchParams(location.search).get("three");
  const base = given ? given.replace(/\/$/, "")
                     : location.protocol === "file:" ? "file:///usr/share/javascript/three" : "/javascript/three";
  const script = (src) => new Promise((resolve, reject) => {
    const s = document.createElement("script");
    s.src = src;
    s.onload = resolve;
    s.onerror = () => reject(new Error(src));
    document.head.appendChild(s);
  });
  script(`${base}/build/three.min.js`)
    .then(() => script(`${base}/examples/js/controls/OrbitControls.js`))
    .then(() => { state.three = window.Viewer3d ? "ready" : "missing"; },
          (e) => { state.three = "missing"; state.threeMissing = e.message; })
    .then(() => {
      $("view").querySelector("option[value='3d']").disabled = state.three !== "ready";
      if (state.replay) setView(state.view);
    });
}

// Shows `view` ("top" or "3d"). The 3D view falls back to the top view, saying why, while
// three.js is missing; while it is still loading, it is shown once it arrives.
function setView(view) {
  state.view = view;
  $("view").value = view;
  let shown = view;
  $("note").textContent = "";
  if (view === "3d" && state.three !== "ready") {
    shown = "top";
    if (state.three === "missing")
      $("note").textContent = `The 3D view needs three.js (apt install libjs-three; or ?three=URL): ` +
                              `cannot load ${state.threeMissing || "viewer3d.js"}. Showing the top view.`;
  }
  $("table").toggleAttribute("hidden", shown !== "top");  // an SVG element has no .hidden
  $("scene3d").hidden = shown !== "3d";
  document.body.dataset.view = shown;
  if (shown === "3d" && state.replay && !state.scene3d)
    state.scene3d = Viewer3d.create($("scene3d"), state.replay, colourOf);
  if (shown === "3d" && state.scene3d) state.scene3d.resize();  // the window may have changed
  render();
}

function showError(text) {
  state.replay = null;
  $("message").textContent = text;
  $("message").dataset.ok = false;
  document.body.dataset.loaded = "error";
}

// What is wrong with a parsed replay, or null: every part render() reads, checked before it
// reads them, so a foreign or damaged file is named as such instead of drawing nothing.
function replayProblem(replay) {
  if (!replay || typeof replay !== "object" || replay.format !== "manip-replay-1")
    return "This is not a manip replay (format manip-replay-1).";
  for (const key of ["links", "objects", "frames", "events"])
    if (!Array.isArray(replay[key])) return `This replay is damaged: it has no '${key}' list.`;
  const links = replay.links.length;
  for (const [i, f] of replay.frames.entries()) {
    if (!f || typeof f.t !== "number" || !Array.isArray(f.links) || !Array.isArray(f.objects))
      return `This replay is damaged: frame ${i} lacks its time, links or objects.`;
    if (f.links.length !== links)
      return `This replay is damaged: frame ${i} has ${f.links.length} link poses, the arm has ${links}.`;
  }
  return null;
}

// A replay as text, from a file: text that is not JSON (a file cut short) says so.
function loadText(text) {
  let replay;
  try {
    replay = JSON.parse(text);
  } catch (e) {
    showError(`This file is not a replay: it is not JSON (cut short?): ${e.message}`);
    return;
  }
  load(replay);
}

function load(replay) {
  const problem = replayProblem(replay);
  if (problem) {
    showError(problem);
    return;
  }
  state.replay = replay;
  state.frame = 0;
  if (state.scene3d) state.scene3d.dispose();
  state.scene3d = null;  // a new replay: a new 3D scene, when it is shown
  $("scene3d").innerHTML = "";
  $("scrub").max = Math.max(0, replay.frames.length - 1);
  drawBoard(replay.board);
  const time = new URLSearchParams(location.search).get("time");
  if (time === "end") state.frame = replay.frames.length - 1;
  else if (time !== null) seek(parseFloat(time));
  document.body.dataset.loaded = "true";
  // The top view stays the default for a planar arm; a spatial arm cannot be seen from above.
  const view = new URLSearchParams(location.search).get("view");
  // A view the user picked wins over ?view=, which wins over the default.
  setView(state.picked || (view === "3d" || view === "top" ? view : replay.spatial ? "3d" : "top"));
}

function seek(time) {
  const frames = state.replay.frames;
  let i = 0;
  while (i + 1 < frames.length && frames[i + 1].t <= time) ++i;
  state.frame = i;
}

function tick(now) {
  if (!state.playing || !state.replay) return;
  if (state.last !== null) {
    const frames = state.replay.frames;
    const target = frames[state.frame].t + ((now - state.last) / 1000) * state.speed;
    seek(target);
    if (state.frame >= frames.length - 1) togglePlay();
    render();
  }
  state.last = now;
  requestAnimationFrame(tick);
}

function togglePlay() {
  state.playing = !state.playing;
  state.last = null;
  $("play").textContent = state.playing ? "Pause" : "Play";
  if (state.playing) requestAnimationFrame(tick);
}

function step(by) {
  if (!state.replay) return;
  state.frame = Math.min(Math.max(0, state.frame + by), state.replay.frames.length - 1);
  render();
}

$("play").addEventListener("click", togglePlay);
$("back").addEventListener("click", () => step(-1));
$("forward").addEventListener("click", () => step(1));
$("scrub").addEventListener("input", (e) => { state.frame = parseInt(e.target.value, 10); render(); });
$("speed").addEventListener("change", (e) => { state.speed = parseFloat(e.target.value); });
// A view the user picked is kept for the replays loaded after it.
$("view").addEventListener("change", (e) => {
  state.picked = e.target.value;
  if (state.replay) setView(state.picked);
});
$("file").addEventListener("change", (e) => {
  const file = e.target.files[0];
  if (file) file.text().then(loadText, (e) => showError(`Cannot read ${file.name}: ${e}`));
});
document.addEventListener("keydown", (e) => {
  if (e.key === " ") togglePlay();
  if (e.key === "ArrowRight") step(1);
  if (e.key === "ArrowLeft") step(-1);
});

loadThree();
const params = new URLSearchParams(location.search);
// A replay given by a script (for file:// pages, which cannot fetch): as data in
// window.REPLAY_DATA, or as the file's text in window.REPLAY_TEXT.
const loadGiven = () => (window.REPLAY_TEXT !== undefined ? loadText(window.REPLAY_TEXT) : load(window.REPLAY_DATA));
if (window.REPLAY_DATA || window.REPLAY_TEXT !== undefined) loadGiven();
if (params.get("script")) {
  const script = document.createElement("script");
  script.src = params.get("script");
  script.onload = loadGiven;
  script.onerror = () => showError(`Cannot load the script ${params.get("script")}.`);
  document.body.appendChild(script);
} else if (params.get("replay")) {
  fetch(params.get("replay"))
    .then((r) => (r.ok ? r.text() : Promise.reject(new Error(`HTTP ${r.status}`))))
    .then(loadText)
    .catch((e) => showError(`Cannot load the replay ${params.get("replay")}: ${e.message}`));
}
