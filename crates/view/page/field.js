// The field to scale: the view (metres of the home field frame to canvas pixels) and the
// picture of the carpet, walls, lines, goals, markers and the penalised robots' bench, drawn
// once into an offscreen canvas.

const CLASS_COLOURS = {
  orange: "#ff8c1a",
  pink: "#ff5fb0",
  yellow: "#f2d21b",
  cyan: "#36c5f0",
  green: "#1b6b2a",
  white: "#ffffff",
  red: "#e0302a",
  blue: "#2a5ee0",
  background: "#808080",
};
const CARPET = "#3e9142";
const SURROUND = "#2a2e33";

// Penalised robots wait off the field beside its right-hand wall (the simulator puts them
// 0.8 m beyond it); the view keeps a strip for them there.
const BENCH_BEYOND_WALL = 0.8;
const BENCH_HALF_DEPTH = 0.25;

// The view of `field` in a canvas of `width` x `height` pixels, `ratio` pixels a CSS pixel:
// room around the carpet for the goals, the markers and the penalised robots' bench.
function makeView(field, width, height, ratio) {
  const halfX = field.carpet.length / 2 + field.goals.depth + 0.12;
  const top = field.carpet.width / 2 + 0.25;
  const bottom = -(field.carpet.width / 2 + BENCH_BEYOND_WALL + BENCH_HALF_DEPTH + 0.05);
  const scale = Math.min(width / (2 * halfX), height / (top - bottom));
  return {
    width: width,
    height: height,
    ratio: ratio,
    scale: scale,
    cx: width / 2,
    cy: height / 2 + ((top + bottom) / 2) * scale,
    toCanvas: function (x, y) { return [this.cx + x * scale, this.cy - y * scale]; },
  };
}

// The bench strip, with its label.
function drawBench(ctx, view, field) {
  const y = -(field.carpet.width / 2 + BENCH_BEYOND_WALL);
  const a = view.toCanvas(-field.carpet.length / 2, y + BENCH_HALF_DEPTH);
  const b = view.toCanvas(field.carpet.length / 2, y - BENCH_HALF_DEPTH);
  ctx.save();
  ctx.setLineDash([6 * view.ratio, 4 * view.ratio]);
  ctx.strokeStyle = "rgba(255, 255, 255, 0.35)";
  ctx.lineWidth = 1 * view.ratio;
  ctx.strokeRect(a[0], a[1], b[0] - a[0], b[1] - a[1]);
  ctx.fillStyle = "rgba(255, 255, 255, 0.45)";
  ctx.font = Math.round(12 * view.ratio) + "px sans-serif";
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText("penalised robots wait here", a[0] + 8 * view.ratio, (a[1] + b[1]) / 2);
  ctx.restore();
}

function carpetOutline(field) {
  const l = field.carpet.length / 2;
  const w = field.carpet.width / 2;
  const c = field.carpet.corner_cut;
  return [[-l + c, w], [l - c, w], [l, w - c], [l, -w + c], [l - c, -w], [-l + c, -w], [-l, -w + c], [-l, w - c]];
}

function pathOf(ctx, view, points) {
  ctx.beginPath();
  points.forEach(function (point, index) {
    const p = view.toCanvas(point[0], point[1]);
    if (index === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
  });
  ctx.closePath();
}

function drawGoal(ctx, view, field, sign, colour) {
  const l = field.carpet.length / 2;
  const half = field.goals.width / 2;
  const depth = field.goals.depth;
  pathOf(ctx, view, [[sign * l, half], [sign * (l + depth), half], [sign * (l + depth), -half], [sign * l, -half]]);
  ctx.fillStyle = CLASS_COLOURS[colour] || colour;
  ctx.fill();
  ctx.lineWidth = Math.max(1, 0.02 * view.scale);
  ctx.strokeStyle = "#222";
  ctx.stroke();
}

function drawMarker(ctx, view, shape, marker) {
  const p = view.toCanvas(marker.x, marker.y);
  const r = Math.max(shape.radius * 1.4 * view.scale, 5);
  ctx.beginPath();
  ctx.arc(p[0], p[1], r, 0, 2 * Math.PI);
  ctx.fillStyle = CLASS_COLOURS[marker.top];
  ctx.fill();
  ctx.lineWidth = Math.max(1, view.scale * 0.006);
  ctx.strokeStyle = "#111";
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(p[0], p[1], r * 0.5, 0, 2 * Math.PI);
  ctx.fillStyle = CLASS_COLOURS[marker.bottom];
  ctx.fill();
}

// The static picture of `field` in `view`, as a canvas to copy each frame.
function drawFieldPicture(field, view) {
  const canvas = document.createElement("canvas");
  canvas.width = view.width;
  canvas.height = view.height;
  const ctx = canvas.getContext("2d");
  ctx.fillStyle = SURROUND;
  ctx.fillRect(0, 0, view.width, view.height);
  drawGoal(ctx, view, field, 1, field.goals.attacked_colour);
  drawGoal(ctx, view, field, -1, field.goals.defended_colour);
  pathOf(ctx, view, carpetOutline(field));
  ctx.fillStyle = CARPET;
  ctx.fill();
  ctx.lineWidth = Math.max(2, 0.04 * view.scale);
  ctx.strokeStyle = "#f4f4f4";
  ctx.stroke();
  const lines = field.lines;
  const l = field.carpet.length / 2;
  const w = field.carpet.width / 2;
  ctx.strokeStyle = "rgba(255, 255, 255, 0.9)";
  ctx.lineWidth = Math.max(1, lines.width * view.scale);
  ctx.beginPath();
  let a = view.toCanvas(0, w);
  let b = view.toCanvas(0, -w);
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
  const centre = view.toCanvas(0, 0);
  ctx.beginPath();
  ctx.arc(centre[0], centre[1], (lines.centre_circle_diameter / 2) * view.scale, 0, 2 * Math.PI);
  ctx.stroke();
  for (const sign of [1, -1]) {
    const inner = sign * (l - lines.penalty_area_depth);
    const half = lines.penalty_area_width / 2;
    ctx.beginPath();
    a = view.toCanvas(sign * l, half);
    ctx.moveTo(a[0], a[1]);
    b = view.toCanvas(inner, half);
    ctx.lineTo(b[0], b[1]);
    b = view.toCanvas(inner, -half);
    ctx.lineTo(b[0], b[1]);
    b = view.toCanvas(sign * l, -half);
    ctx.lineTo(b[0], b[1]);
    ctx.stroke();
  }
  ctx.beginPath();
  ctx.arc(centre[0], centre[1], Math.max(1.5, 0.015 * view.scale), 0, 2 * Math.PI);
  ctx.fillStyle = "#fff";
  ctx.fill();
  for (const marker of field.markers) {
    drawMarker(ctx, view, field.marker_shape, marker);
  }
  drawBench(ctx, view, field);
  ctx.fillStyle = "rgba(255, 255, 255, 0.55)";
  ctx.font = Math.round(12 * view.ratio) + "px sans-serif";
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  const labelX = view.toCanvas(l + field.goals.depth / 2, 0);
  ctx.save();
  ctx.translate(labelX[0] + (field.goals.depth / 2 + 0.06) * view.scale, labelX[1]);
  ctx.rotate(Math.PI / 2);
  ctx.fillText("home attacks", 0, 0);
  ctx.restore();
  ctx.save();
  const labelAway = view.toCanvas(-l - field.goals.depth / 2, 0);
  ctx.translate(labelAway[0] - (field.goals.depth / 2 + 0.06) * view.scale, labelAway[1]);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText("away attacks", 0, 0);
  ctx.restore();
  return canvas;
}
