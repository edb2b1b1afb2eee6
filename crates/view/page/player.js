// The player: the clock of the page (play, pause, speed, seek), the controls and keys, the URL's
// fragment (#t=SECONDS&goal=N&follow=N&speed=S&play=0|1&field=0|1&radial=0|1&probe&bench=FRAMES;
// goals and robots counted from 1, as the keys and the list count them, follow=0 for nobody;
// field and radial show or hide the followed robot's layers), and the hook for
// tests and scripts, window.cmpackViewer. `probe` writes what the page shows into the element
// #cmpack-probe as JSON after each drawing, with when the script began, when the data was read
// and when the first frame was drawn (performance.now(), ms since navigation); `bench` first
// draws FRAMES frames as 16x playback at 60 frames a second would, timing each, and reports the
// times in the probe. Drawing is on a canvas, redrawn on each animation frame while playing and
// only on changes otherwise.

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
const STEP_SECONDS = 5;
const LONG_STEP_SECONDS = 30;

const pageErrors = [];
window.addEventListener("error", function (event) { pageErrors.push(String(event.message)); });

function parseFragment() {
  const options = {};
  for (const part of window.location.hash.replace(/^#/, "").split("&")) {
    if (!part) continue;
    const pair = part.split("=");
    options[decodeURIComponent(pair[0])] = pair.length > 1 ? decodeURIComponent(pair[1]) : "";
  }
  return options;
}

// The viewer of `replay`, read from the page at `scriptStartMs` and ready at `loadedMs`.
function startViewer(replay, scriptStartMs, loadedMs) {
  const fragment = parseFragment();
  const canvas = document.getElementById("field");
  const ctx = canvas.getContext("2d");
  const start = replay.times[0] / 1000;
  const state = {
    t: start,
    playing: fragment.play !== "0",
    speed: 1,
    follow: -1,
    messages: true,
    allBeliefs: false,
    roles: true,
    supportField: true,
    radial: true,
    dirty: true,
    view: null,
    picture: null,
    moment: null,
    drawn: 0,
    drawMs: 0,
    drawMsMax: 0,
    firstFrameMs: null,
    bench: null,
  };
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");

  function seek(t) {
    state.t = Math.min(Math.max(t, start), replay.duration);
    state.dirty = true;
  }
  function setPlaying(playing) {
    state.playing = playing && state.t < replay.duration;
    playButton.textContent = state.playing ? "Pause" : "Play";
    state.dirty = true;
  }
  function setSpeed(speed) {
    state.speed = SPEEDS.indexOf(speed) >= 0 ? speed : 1;
    speedSelect.value = String(state.speed);
    state.dirty = true;
  }
  function follow(index) {
    state.follow = index >= 0 && index < replay.robots ? index : -1;
    panel.select.value = String(state.follow);
    state.dirty = true;
  }
  function stepSpeed(direction) {
    const index = SPEEDS.indexOf(state.speed) + direction;
    setSpeed(SPEEDS[Math.min(Math.max(index, 0), SPEEDS.length - 1)]);
  }
  function jumpToEvent(direction, goalsOnly) {
    const events = goalsOnly ? replay.goals : replay.meta.events;
    const candidates = events.filter(function (event) {
      return direction > 0 ? event.t > state.t + 1e-6 : event.t < state.t - 0.5;
    });
    if (candidates.length) seek(direction > 0 ? candidates[0].t : candidates[candidates.length - 1].t);
  }

  const panel = setupPanel(replay, seek, follow);
  const camera = setupCamera(replay);
  const timeline = makeTimeline(document.getElementById("timeline"), replay, seek);
  SPEEDS.forEach(function (speed) {
    const option = document.createElement("option");
    option.value = String(speed);
    option.textContent = speed + "x";
    speedSelect.appendChild(option);
  });
  speedSelect.addEventListener("change", function () { setSpeed(Number(speedSelect.value)); });
  playButton.addEventListener("click", function () { setPlaying(!state.playing); });
  const toggles = {
    "show-all-beliefs": "allBeliefs",
    "show-messages": "messages",
    "show-roles": "roles",
    "show-support-field": "supportField",
    "show-radial": "radial",
  };
  Object.keys(toggles).forEach(function (id) {
    const box = document.getElementById(id);
    box.addEventListener("change", function () { state[toggles[id]] = box.checked; state.dirty = true; });
  });
  function toggle(id) {
    const box = document.getElementById(id);
    box.checked = !box.checked;
    state[toggles[id]] = box.checked;
    state.dirty = true;
  }

  document.addEventListener("keydown", function (event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const frame = 1 / replay.meta.header.frame_rate;
    const key = event.key;
    if (key === " ") setPlaying(!state.playing);
    else if (key === "ArrowRight") seek(state.t + (event.shiftKey ? LONG_STEP_SECONDS : STEP_SECONDS));
    else if (key === "ArrowLeft") seek(state.t - (event.shiftKey ? LONG_STEP_SECONDS : STEP_SECONDS));
    else if (key === ".") seek(state.t + frame);
    else if (key === ",") seek(state.t - frame);
    else if (key === "+" || key === "=") stepSpeed(1);
    else if (key === "-" || key === "_") stepSpeed(-1);
    else if (key === "g" || key === "G") jumpToEvent(event.shiftKey ? -1 : 1, true);
    else if (key === "e" || key === "E") jumpToEvent(event.shiftKey ? -1 : 1, false);
    else if (key === "b" || key === "B") toggle("show-all-beliefs");
    else if (key === "m" || key === "M") toggle("show-messages");
    else if (key === "r" || key === "R") toggle("show-roles");
    else if (key === "f" || key === "F") toggle("show-support-field");
    else if (key === "s" || key === "S") toggle("show-radial");
    else if (key === "Home") seek(start);
    else if (key === "End") seek(replay.duration);
    else if (key >= "0" && key <= "9") follow(Number(key) - 1);
    else return;
    event.preventDefault();
  });

  function resize() {
    const ratio = window.devicePixelRatio || 1;
    const rect = canvas.getBoundingClientRect();
    canvas.width = Math.max(1, Math.round(rect.width * ratio));
    canvas.height = Math.max(1, Math.round(rect.height * ratio));
    state.view = makeView(replay.meta.field, canvas.width, canvas.height, ratio);
    state.picture = drawFieldPicture(replay.meta.field, state.view);
    resizeTimeline(timeline);
    state.dirty = true;
  }

  function writeProbe() {
    const view = state.view;
    const rect = canvas.getBoundingClientRect();
    const referee = refereeAt(replay, state.t);
    const probe = {
      t: state.t,
      frame: state.moment.frame,
      frame_time: state.moment.frameTime,
      score: referee.score,
      score_text: document.getElementById("score").textContent,
      canvas: { left: rect.left, top: rect.top, width: rect.width, height: rect.height },
      origin: [view.cx / view.ratio, view.cy / view.ratio],
      pixels_per_metre: view.scale / view.ratio,
      script_start_ms: scriptStartMs,
      loaded_ms: loadedMs,
      first_frame_ms: state.firstFrameMs,
      follow: state.follow,
      camera: camera ? cameraProbe(camera) : null,
      frames_drawn: state.drawn,
      draw_ms_mean: state.drawMs / Math.max(state.drawn, 1),
      bench: state.bench,
      errors: pageErrors,
    };
    document.getElementById("cmpack-probe").textContent = JSON.stringify(probe);
  }

  function draw() {
    const began = performance.now();
    state.moment = momentAt(replay, state.t);
    drawScene(ctx, state.view, replay, state.picture, state.moment, state);
    drawTimeline(timeline, state.t);
    updatePanel(panel, replay, state.moment, state.follow);
    drawCamera(camera, replay, state.moment);
    // Tenths counted whole first: 8.2 s is 82 tenths, where (8.2 % 1) * 10 falls short of 2.
    const tenths = Math.floor(state.t * 10 + 1e-6);
    setText("time", clockText(tenths / 10) + "." + (tenths % 10) + " / " + clockText(replay.duration));
    const took = performance.now() - began;
    state.drawn += 1;
    state.drawMs += took;
    state.drawMsMax = Math.max(state.drawMsMax, took);
    if (state.firstFrameMs === null) state.firstFrameMs = performance.now();
    if ("probe" in fragment) writeProbe();
    state.dirty = false;
  }

  // Draws `frames` frames 16/60 s of match apart from where the page is, each carried out on the
// canvas, timing each, and puts it back.
  function bench(frames) {
    const from = state.t;
    const times = [];
    for (let k = 0; k < frames; k++) {
      seek(from + (k * 16) / 60);
      const began = performance.now();
      draw();
      // Reading a pixel makes the canvas carry out what was drawn, as showing it would; without
      // it the drawing piles up and every hundred or so frames one pays for all of them.
      ctx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - began);
    }
    const slowest = times.indexOf(Math.max.apply(null, times));
    times.sort(function (a, b) { return a - b; });
    const total = times.reduce(function (sum, value) { return sum + value; }, 0);
    state.bench = {
      frames: frames,
      mean_ms: total / Math.max(frames, 1),
      p95_ms: times[Math.floor(0.95 * (frames - 1))] || 0,
      max_ms: times[frames - 1] || 0,
      slowest: slowest,
    };
    seek(from);
    draw();
  }

  let last = null;
  function tick(now) {
    if (state.playing && last !== null) {
      state.t = Math.min(state.t + ((now - last) / 1000) * state.speed, replay.duration);
      if (state.t >= replay.duration) setPlaying(false);
      state.dirty = true;
    }
    last = now;
    if (state.dirty) draw();
    window.requestAnimationFrame(tick);
  }

  for (const pair of [["field", "show-support-field"], ["radial", "show-radial"]]) {
    if (fragment[pair[0]] !== undefined && (fragment[pair[0]] === "0") === document.getElementById(pair[1]).checked) {
      toggle(pair[1]);
    }
  }
  if (fragment.speed) setSpeed(Number(fragment.speed)); else setSpeed(1);
  if (fragment.follow !== undefined) follow(Number(fragment.follow) - 1); else follow(-1);
  if (fragment.t !== undefined) seek(Number(fragment.t));
  if (fragment.goal !== undefined) {
    const goal = replay.goals[Number(fragment.goal) - 1];
    if (goal) seek(goal.t);
  }
  setPlaying(state.playing);
  resize();
  draw();
  if (fragment.bench !== undefined) {
    bench(Number(fragment.bench));
  }
  new ResizeObserver(function () { resize(); draw(); }).observe(document.getElementById("stage"));
  window.requestAnimationFrame(tick);

  window.cmpackViewer = {
    seek: function (t) { seek(t); draw(); },
    play: function () { setPlaying(true); },
    pause: function () { setPlaying(false); },
    setSpeed: setSpeed,
    follow: function (index) { follow(index); draw(); },
    time: function () { return state.t; },
    duration: replay.duration,
    goals: replay.goals.map(function (goal) { return goal.t; }),
    moment: function () { return state.moment; },
    toPage: function (x, y) {
      const p = state.view.toCanvas(x, y);
      const rect = canvas.getBoundingClientRect();
      return [rect.left + p[0] / state.view.ratio, rect.top + p[1] / state.view.ratio];
    },
    pixel: function (x, y) {
      const p = state.view.toCanvas(x, y);
      return Array.from(ctx.getImageData(Math.round(p[0]), Math.round(p[1]), 1, 1).data);
    },
    stats: function () {
      return { frames: state.drawn, draw_ms_mean: state.drawMs / Math.max(state.drawn, 1), draw_ms_max: state.drawMsMax, first_frame_ms: state.firstFrameMs };
    },
    errors: pageErrors,
  };
}

// Says on the page, and on the console, why the match cannot be shown.
function showFailure(error) {
  const banner = document.getElementById("banner");
  banner.textContent = "cannot show the match: " + error.message;
  banner.className = "penalty";
  console.error("cmpack viewer: " + error.message);
}

(function () {
  const scriptStartMs = performance.now();
  let loading;
  try {
    loading = loadReplay();
  } catch (error) {
    loading = Promise.reject(error);
  }
  loading.then(function (replay) { startViewer(replay, scriptStartMs, performance.now()); }).catch(showFailure);
})();
