// The recorded robot's camera (cmpack match --record-camera) beside the field: each camera frame
// as its vision classified it, every pixel in its colour class's colour, with the boxes of what
// it recognised and their labels (crates/view/src/camera_frames.rs), at the moment shown.

const CAMERA_SCALE = 1.5;
const PERCEPT_COLOURS = { ball: "#ff8c1a", marker: "#ff4fd8", goal: "#ffffff", robot: "#ffe600" };

// Where each camera frame is in the camera bytes: its recorded frame's index and byte offset.
function indexCamera(buffer, meta) {
  const frames = [];
  const offsets = [];
  if (!meta) return { frames: frames, offsets: offsets, data: new DataView(buffer) };
  const data = new DataView(buffer);
  let at = 0;
  while (at < buffer.byteLength) {
    if (at + 6 > buffer.byteLength) throw new Error("the page's camera frames are cut short");
    frames.push(data.getUint32(at, true));
    offsets.push(at + 4);
    at += 6 + 3 * data.getUint16(at + 4, true);
    at += 1 + 9 * data.getUint8(at);
  }
  if (at !== buffer.byteLength || frames.length !== meta.count) {
    throw new Error("the page's camera holds " + frames.length + " frames, not " + meta.count);
  }
  return { frames: frames, offsets: offsets, data: data };
}

// The camera's drawing state: the page's canvas, a frame-sized canvas and the frame on it.
function setupCamera(replay) {
  const meta = replay.meta.camera;
  if (!meta) return null;
  const section = document.getElementById("camera-section");
  section.hidden = false;
  const player = replay.players[meta.robot];
  document.getElementById("camera-title").textContent = "Camera of " + player.name;
  const canvas = document.getElementById("camera");
  canvas.width = Math.round(meta.size[0] * CAMERA_SCALE);
  canvas.height = Math.round(meta.size[1] * CAMERA_SCALE);
  const frame = document.createElement("canvas");
  frame.width = meta.size[0];
  frame.height = meta.size[1];
  const colours = meta.classes.map(function (entry) { return entry[1]; });
  return { meta: meta, canvas: canvas, frame: frame, colours: colours, shown: -1 };
}

// The camera frame at or before recorded frame `index`, or -1.
function cameraFrameAt(camera, index) {
  let low = 0;
  let high = camera.frames.length - 1;
  if (high < 0 || camera.frames[0] > index) return -1;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (camera.frames[middle] <= index) low = middle; else high = middle - 1;
  }
  return low;
}

// Draws the camera frame of `moment` (the last one taken at or before it).
function drawCamera(camera, replay, moment) {
  if (!camera) return;
  const k = cameraFrameAt(replay.camera, moment.frame);
  if (k === camera.shown) return;
  camera.shown = k;
  const ctx = camera.canvas.getContext("2d");
  ctx.fillStyle = "#000";
  ctx.fillRect(0, 0, camera.canvas.width, camera.canvas.height);
  const note = document.getElementById("camera-note");
  if (k < 0) {
    note.textContent = "no camera frame yet";
    return;
  }
  const data = replay.camera.data;
  let at = replay.camera.offsets[k];
  const runs = data.getUint16(at, true);
  at += 2;
  const frameCtx = camera.frame.getContext("2d");
  const image = frameCtx.createImageData(camera.frame.width, camera.frame.height);
  let pixel = 0;
  for (let r = 0; r < runs; r++, at += 3) {
    const colour = camera.colours[data.getUint8(at)] || [255, 0, 255];
    const end = pixel + data.getUint16(at + 1, true);
    for (; pixel < end; pixel++) {
      image.data[4 * pixel] = colour[0];
      image.data[4 * pixel + 1] = colour[1];
      image.data[4 * pixel + 2] = colour[2];
      image.data[4 * pixel + 3] = 255;
    }
  }
  frameCtx.putImageData(image, 0, 0);
  ctx.imageSmoothingEnabled = false;
  ctx.drawImage(camera.frame, 0, 0, camera.canvas.width, camera.canvas.height);
  const boxes = data.getUint8(at);
  at += 1;
  const labels = [];
  ctx.lineWidth = 1.5;
  ctx.font = "11px sans-serif";
  ctx.textBaseline = "bottom";
  for (let b = 0; b < boxes; b++, at += 9) {
    const label = camera.meta.labels[data.getUint8(at)];
    const bounds = [1, 3, 5, 7].map(function (offset) { return data.getUint16(at + offset, true); });
    const x = bounds[0] * CAMERA_SCALE;
    const y = bounds[1] * CAMERA_SCALE;
    const w = (bounds[2] + 1 - bounds[0]) * CAMERA_SCALE;
    const h = (bounds[3] + 1 - bounds[1]) * CAMERA_SCALE;
    ctx.strokeStyle = PERCEPT_COLOURS[label[0]] || "#fff";
    ctx.strokeRect(x, y, w, h);
    ctx.fillStyle = ctx.strokeStyle;
    ctx.fillText(label[1], x, Math.max(y, 12));
    labels.push(label[1]);
  }
  const taken = replay.times[replay.camera.frames[k]] / 1000;
  note.textContent = "frame at " + taken.toFixed(2) + " s: " + (labels.length ? labels.join(", ") : "nothing recognised");
}

// What the camera shows, for the page's probe: the camera frame's number and where its canvas is.
function cameraProbe(camera) {
  const rect = camera.canvas.getBoundingClientRect();
  return { shown: camera.shown, left: rect.left, top: rect.top, width: rect.width, height: rect.height };
}
