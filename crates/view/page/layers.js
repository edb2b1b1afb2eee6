// The followed robot's layers beside its beliefs: the potential field its supporter's plan was
// made over (the CMPack'02 report's 4.3), shaded from dark (low: where it heads) to light (high),
// with the plan's target; and its radial model (the visual sonar's memory, 1.4.2), drawn around
// where the robot truly stands, so that what it remembers can be held against what is there.

// The gallery's ramp for potential fields (crates/cli/src/contour_bands.rs), from the lowest up.
const FIELD_RAMP = [[25, 15, 60], [45, 75, 145], [30, 145, 140], [110, 200, 95], [250, 235, 130]];
const FIELD_ALPHA = 0.62;
const PLAN_COLOUR = "#ffec78";
const RADIAL_COLOURS = {
  wall: "#ffffff",
  stripe: "#c7a6ff",
  robot: "#8c8c8c",
  red_robot: TEAM_COLOURS.home,
  blue_robot: TEAM_COLOURS.away,
  ball: CLASS_COLOURS.orange,
  cyan_goal: CLASS_COLOURS.cyan,
  yellow_goal: CLASS_COLOURS.yellow,
};

// The ramp's colour `along` (0 lowest, 1 highest) of the way up, as [r, g, b].
function rampColour(along) {
  const scaled = Math.min(Math.max(along, 0), 1) * (FIELD_RAMP.length - 1);
  const index = Math.min(Math.floor(scaled), FIELD_RAMP.length - 2);
  const fraction = scaled - index;
  const from = FIELD_RAMP[index];
  const to = FIELD_RAMP[index + 1];
  return [0, 1, 2].map(function (k) { return Math.round(from[k] + (to[k] - from[k]) * fraction); });
}

// One small canvas holding the last field drawn, a pixel a cell, the highest y on top.
const fieldImage = { grid: null, canvas: null };

function supportFieldCanvas(replay, grid) {
  if (fieldImage.grid === grid) return fieldImage.canvas;
  const layout = replay.meta.support_fields;
  const canvas = fieldImage.canvas || document.createElement("canvas");
  canvas.width = layout.columns;
  canvas.height = layout.rows;
  const context = canvas.getContext("2d");
  const image = context.createImageData(layout.columns, layout.rows);
  const base = grid * replay.fieldCells;
  for (let row = 0; row < layout.rows; row++) {
    for (let column = 0; column < layout.columns; column++) {
      const level = replay.fieldLevels[base + row * layout.columns + column];
      const out = ((layout.rows - 1 - row) * layout.columns + column) * 4;
      if (level === 0) continue;
      const colour = rampColour((level - 1) / 254);
      image.data[out] = colour[0];
      image.data[out + 1] = colour[1];
      image.data[out + 2] = colour[2];
      image.data[out + 3] = Math.round(255 * FIELD_ALPHA);
    }
  }
  context.putImageData(image, 0, 0);
  fieldImage.grid = grid;
  fieldImage.canvas = canvas;
  return canvas;
}

// The followed supporter's field over the carpet, under everything but the carpet itself.
function drawSupportField(ctx, view, replay, robot) {
  if (!robot.support || robot.support.grid === null || robot.penalised) return;
  const layout = replay.meta.support_fields;
  const left = layout.first_centre[0] - layout.spacing / 2;
  const bottom = layout.first_centre[1] - layout.spacing / 2;
  const topLeft = view.toCanvas(left, bottom + layout.rows * layout.spacing);
  const bottomRight = view.toCanvas(left + layout.columns * layout.spacing, bottom);
  ctx.save();
  ctx.imageSmoothingEnabled = true;
  ctx.drawImage(supportFieldCanvas(replay, robot.support.grid), topLeft[0], topLeft[1],
    bottomRight[0] - topLeft[0], bottomRight[1] - topLeft[1]);
  ctx.restore();
}

// Where the followed supporter's plan leads: a cross, and a dashed line from the robot to it.
function drawSupportTarget(ctx, view, robot) {
  if (!robot.support || robot.penalised) return;
  const ratio = view.ratio;
  const from = view.toCanvas(robot.x, robot.y);
  const to = view.toCanvas(robot.support.x, robot.support.y);
  const arm = 6 * ratio;
  ctx.save();
  ctx.strokeStyle = PLAN_COLOUR;
  ctx.lineWidth = 1.5 * ratio;
  ctx.setLineDash([5 * ratio, 4 * ratio]);
  ctx.beginPath();
  ctx.moveTo(from[0], from[1]);
  ctx.lineTo(to[0], to[1]);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.lineWidth = 2.5 * ratio;
  ctx.beginPath();
  ctx.moveTo(to[0] - arm, to[1] - arm);
  ctx.lineTo(to[0] + arm, to[1] + arm);
  ctx.moveTo(to[0] - arm, to[1] + arm);
  ctx.lineTo(to[0] + arm, to[1] - arm);
  ctx.stroke();
  ctx.restore();
}

// The followed robot's radial model at `moment`, around its true pose.
function drawRadialModel(ctx, view, replay, moment, index) {
  const robot = moment.robots[index];
  if (robot.penalised) return;
  const points = radialPointsAt(replay.radial, index, moment.frame);
  const cos = Math.cos(robot.theta);
  const sin = Math.sin(robot.theta);
  const ratio = view.ratio;
  ctx.save();
  ctx.lineWidth = 1 * ratio;
  ctx.strokeStyle = "rgba(0, 0, 0, 0.7)";
  for (const point of points) {
    const x = robot.x + cos * point[1] - sin * point[2];
    const y = robot.y + sin * point[1] + cos * point[2];
    const p = view.toCanvas(x, y);
    ctx.beginPath();
    ctx.arc(p[0], p[1], 3 * ratio, 0, 2 * Math.PI);
    ctx.fillStyle = RADIAL_COLOURS[replay.meta.radial_kinds[point[0]]] || "#ff00ff";
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
  return points.length;
}
