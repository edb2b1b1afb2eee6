// The replay as the page carries it: the JSON document (header, field, calls, messages), the
// tracks, quantised numbers packed and compressed (crates/view/src/pack.rs), inflated here into
// typed arrays (crates/view/src/tracks.rs), the supporters' sampled fields
// (crates/view/src/support_fields.rs), the radial models (crates/view/src/radial_points.rs) and
// any recorded camera (crates/view/src/camera_frames.rs);
// and what a moment of the match looks like, interpolated between the two frames around it.

const PAGE_LAYOUT = 4;
const NO_FIELD = 0xffff;
const TEAM_COLOURS = { home: "#d7263d", away: "#1f5fd6" };
const TEAM_LIGHT = { home: "#ff8a8a", away: "#8fb4ff" };

const BASE64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The bytes of base64 `text` (with its padding), without building a string of them on the way.
function decodeBase64(text) {
  const values = new Uint8Array(128);
  for (let i = 0; i < BASE64.length; i++) values[BASE64.charCodeAt(i)] = i;
  const padding = text.endsWith("==") ? 2 : text.endsWith("=") ? 1 : 0;
  const bytes = new Uint8Array((text.length / 4) * 3 - padding);
  let out = 0;
  for (let i = 0; i < text.length; i += 4) {
    const group = (values[text.charCodeAt(i)] << 18) | (values[text.charCodeAt(i + 1)] << 12) |
      (values[text.charCodeAt(i + 2)] << 6) | values[text.charCodeAt(i + 3)];
    if (out < bytes.length) bytes[out++] = group >> 16;
    if (out < bytes.length) bytes[out++] = (group >> 8) & 255;
    if (out < bytes.length) bytes[out++] = group & 255;
  }
  return bytes;
}

// The browser inflates zlib `bytes` (DecompressionStream), to an ArrayBuffer.
function inflate(bytes) {
  if (typeof DecompressionStream === "undefined") {
    return Promise.reject(new Error("this browser cannot inflate the page's data (it lacks DecompressionStream: " +
      "Chrome 80, Firefox 113 and Safari 16.4 have it)"));
  }
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  return new Response(stream).arrayBuffer();
}

// The tracks in the layout the drawing reads (crates/view/src/tracks.rs) from their packed form
// (crates/view/src/pack.rs): the times' differences, then each series' differences, summed.
function unpackTracks(packed, frames, series) {
  const expected = 4 * frames + 2 * frames * series;
  if (packed.byteLength !== expected) {
    throw new Error("the page's tracks hold " + packed.byteLength + " bytes, not " + expected);
  }
  const timeSteps = new Int32Array(packed, 0, frames);
  const times = new Int32Array(frames);
  let time = 0;
  for (let f = 0; f < frames; f++) {
    time = (time + timeSteps[f]) | 0;
    times[f] = time;
  }
  const steps = new Int16Array(packed, 4 * frames, frames * series);
  const ball = new Int16Array(2 * frames);
  const perFrame = series - 2;
  const tracks = new Int16Array(frames * perFrame);
  for (let s = 0; s < series; s++) {
    const into = s < 2 ? ball : tracks;
    const stride = s < 2 ? 2 : perFrame;
    const offset = s < 2 ? s : s - 2;
    const base = s * frames;
    let value = 0;
    for (let f = 0; f < frames; f++) {
      value = ((value + steps[base + f]) << 16) >> 16;
      into[f * stride + offset] = value;
    }
  }
  return { times: times, ball: ball, tracks: tracks };
}

// The replay, once its tracks are inflated: a promise.
function loadReplay() {
  const meta = JSON.parse(document.getElementById("cmpack-meta").textContent);
  if (meta.layout !== PAGE_LAYOUT) {
    throw new Error("page data of layout " + meta.layout + ", this viewer reads " + PAGE_LAYOUT);
  }
  const frames = meta.frames;
  const robots = meta.header.players.length;
  const parts = ["cmpack-tracks", "cmpack-fields", "cmpack-radial", "cmpack-camera"].map(function (id) {
    const element = document.getElementById(id);
    const bytes = decodeBase64(element.textContent.trim());
    element.textContent = "";
    return inflate(bytes);
  });
  return Promise.all(parts).then(function (inflated) {
    const packed = inflated[0];
    const unpacked = unpackTracks(packed, frames, 2 + robots * meta.robot_channels);
    const layout = meta.support_fields;
    const cells = layout.columns * layout.rows;
    if (inflated[1].byteLength !== layout.count * cells) {
      throw new Error("the page's supporter fields hold " + inflated[1].byteLength + " bytes, not " + layout.count * cells);
    }
    const channels = {};
    meta.channels.forEach(function (name, index) { channels[name] = index; });
    const flags = {};
    meta.flags.forEach(function (pair) { flags[pair[0]] = pair[1]; });
    return {
      meta: meta,
      frames: frames,
      robots: robots,
      stride: meta.robot_channels,
      channels: channels,
      flags: flags,
      times: unpacked.times,
      ball: unpacked.ball,
      tracks: unpacked.tracks,
      players: meta.header.players.map(function (id, index) {
        return { index: index, team: id.team, player: id.player, name: id.team + " " + id.player };
      }),
      duration: unpacked.times[frames - 1] / 1000,
      goals: meta.events.filter(function (event) { return event.kind === "goal"; }),
      fieldLevels: new Uint8Array(inflated[1]),
      fieldCells: cells,
      radial: indexRadial(inflated[2], robots, frames, meta),
      camera: indexCamera(inflated[3], meta.camera),
    };
  });
}

// The radial bins (crates/view/src/radial_points.rs): per kept frame its index, then per robot
// a byte per kind per angle bin.
function indexRadial(buffer, robots, frames, meta) {
  const perRobot = meta.radial_kinds.length * meta.radial_bins;
  const perFrame = 4 + robots * perRobot;
  if (buffer.byteLength % perFrame !== 0) throw new Error("the page's radial models are cut short");
  const data = new DataView(buffer);
  const kept = [];
  for (let at = 0; at < buffer.byteLength; at += perFrame) {
    const frame = data.getUint32(at, true);
    if (frame >= frames || (kept.length && frame <= kept[kept.length - 1])) {
      throw new Error("the page's radial models name frame " + frame + " out of order");
    }
    kept.push(frame);
  }
  return {
    bins: new Uint8Array(buffer),
    kept: kept,
    perFrame: perFrame,
    perRobot: perRobot,
    count: meta.radial_bins,
    step: meta.radial_step,
  };
}

// The radial model of robot `r` kept at or before frame `frame`, each point [kind index, x, y]
// in its robot frame (metres); none before the first kept frame.
function radialPointsAt(radial, r, frame) {
  let low = 0;
  let high = radial.kept.length - 1;
  if (high < 0 || radial.kept[0] > frame) return [];
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (radial.kept[middle] <= frame) low = middle; else high = middle - 1;
  }
  const base = low * radial.perFrame + 4 + r * radial.perRobot;
  const points = [];
  for (let k = 0; k < radial.perRobot; k++) {
    const steps = radial.bins[base + k];
    if (steps === 0) continue;
    const angle = ((k % radial.count) * 2 * Math.PI) / radial.count;
    const distance = steps * radial.step;
    points.push([Math.floor(k / radial.count), distance * Math.cos(angle), distance * Math.sin(angle)]);
  }
  return points;
}

// The index of the last frame at or before `t` seconds (the first frame for earlier times).
function frameIndexAt(replay, t) {
  const target = t * 1000;
  let low = 0;
  let high = replay.frames - 1;
  if (target <= replay.times[0]) {
    return 0;
  }
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (replay.times[middle] <= target) {
      low = middle;
    } else {
      high = middle - 1;
    }
  }
  return low;
}

function lerp(a, b, f) {
  return a + (b - a) * f;
}

function lerpAngle(a, b, f) {
  let d = b - a;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return a + d * f;
}

// Everything drawn at `t`: the ball and each robot's truth and beliefs, in metres and radians.
function momentAt(replay, t) {
  const i = frameIndexAt(replay, t);
  const j = Math.min(i + 1, replay.frames - 1);
  const span = replay.times[j] - replay.times[i];
  const f = span > 0 ? Math.min(Math.max((t * 1000 - replay.times[i]) / span, 0), 1) : 0;
  const c = replay.channels;
  const flags = replay.flags;
  const robots = [];
  for (let r = 0; r < replay.robots; r++) {
    const a = (i * replay.robots + r) * replay.stride;
    const b = (j * replay.robots + r) * replay.stride;
    const tr = replay.tracks;
    const mm = function (channel) { return lerp(tr[a + channel], tr[b + channel], f) / 1000; };
    const rad = function (channel) { return lerpAngle(tr[a + channel] / 1e4, tr[b + channel] / 1e4, f); };
    const tenThousandths = function (channel) { return lerp(tr[a + channel], tr[b + channel], f) / 1e4; };
    const bits = tr[a + c.flags];
    const robot = {
      id: replay.players[r],
      x: mm(c.x),
      y: mm(c.y),
      theta: rad(c.theta),
      headPan: rad(c.head_pan),
      role: replay.meta.roles[tr[a + c.role]],
      penalised: (bits & flags.penalised) !== 0,
      seesBall: (bits & flags.sees_ball) !== 0,
      holdsBall: (bits & flags.holds_ball) !== 0,
      belief: null,
      ballBelief: null,
      support: null,
    };
    if (bits & flags.supports) {
      const grid = tr[a + c.support_field] & 0xffff;
      robot.support = {
        x: tr[a + c.support_target_x] / 1000,
        y: tr[a + c.support_target_y] / 1000,
        grid: grid === NO_FIELD ? null : grid,
      };
    }
    if (bits & flags.has_belief) {
      robot.belief = {
        x: mm(c.belief_x),
        y: mm(c.belief_y),
        theta: rad(c.belief_theta),
        sx: mm(c.belief_deviation_x),
        sy: mm(c.belief_deviation_y),
        rho: tenThousandths(c.belief_correlation),
        stheta: tenThousandths(c.belief_deviation_theta),
      };
    }
    if (bits & flags.has_ball_belief) {
      robot.ballBelief = {
        x: mm(c.ball_x),
        y: mm(c.ball_y),
        sx: mm(c.ball_deviation_x),
        sy: mm(c.ball_deviation_y),
        rho: tenThousandths(c.ball_correlation),
      };
    }
    robots.push(robot);
  }
  const ball = replay.ball;
  return {
    t: t,
    frame: i,
    frameTime: replay.times[i] / 1000,
    ball: { x: lerp(ball[2 * i], ball[2 * j], f) / 1000, y: lerp(ball[2 * i + 1], ball[2 * j + 1], f) / 1000 },
    robots: robots,
  };
}

// The referee's state at `t`: the score, the half and when it began, and the latest goal or
// penalty (the calls the banner announces).
function refereeAt(replay, t) {
  const state = { score: [0, 0], half: 1, halfStart: 0, halfOver: false, finished: false, lastCall: null };
  for (const event of replay.meta.events) {
    if (event.t > t + 1e-9) {
      break;
    }
    if (event.kind === "goal") {
      state.score[event.team === "home" ? 0 : 1] += 1;
    } else if (event.kind === "half_started") {
      state.half = event.half;
      state.halfStart = event.t;
      state.halfOver = false;
    } else if (event.kind === "half_ended") {
      state.halfOver = true;
    } else if (event.kind === "finished") {
      state.finished = true;
    }
    if (event.kind === "goal" || event.kind === "penalty") {
      state.lastCall = event;
    }
  }
  return state;
}

// A call as a line of text: "goal: home 2", "penalty (ball holding): away 3".
function describeEvent(event) {
  let what = event.kind.replace(/_/g, " ");
  if (event.reason) {
    what += " (" + event.reason.replace(/_/g, " ") + ")";
  }
  if (event.half) {
    what += " " + event.half;
  }
  const who = event.team ? event.team + (event.player ? " " + event.player : "") : "";
  return who ? what + ": " + who : what;
}

function clockText(seconds) {
  const whole = Math.max(0, Math.floor(seconds));
  const minutes = Math.floor(whole / 60);
  const rest = whole % 60;
  return (minutes < 10 ? "0" : "") + minutes + ":" + (rest < 10 ? "0" : "") + rest;
}
