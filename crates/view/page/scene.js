// One moment drawn over the field: the team messages in flight, every robot (body in its team's
// colour, number, heading, role), the true ball, and for the followed robot where its camera
// points and its beliefs: its believed pose with the position's 2-sigma ellipse and the heading's
// 2-sigma wedge, and its believed ball with its ellipse.

const MESSAGE_FLIGHT = 0.5;
// How far the camera's wedge reaches on the drawing, metres (the camera sees further).
const GAZE_REACH = 1.2;
const SIGMAS = 2;

// Draws the covariance ellipse of deviations `sx`, `sy` and correlation `rho` around (x, y).
function covarianceEllipse(ctx, view, x, y, sx, sy, rho) {
  const a = sx * sx;
  const c = sy * sy;
  const b = rho * sx * sy;
  const mean = (a + c) / 2;
  const spread = Math.sqrt(((a - c) / 2) * ((a - c) / 2) + b * b);
  const major = Math.sqrt(Math.max(mean + spread, 0)) * SIGMAS * view.scale;
  const minor = Math.sqrt(Math.max(mean - spread, 0)) * SIGMAS * view.scale;
  const angle = 0.5 * Math.atan2(2 * b, a - c);
  const p = view.toCanvas(x, y);
  ctx.beginPath();
  ctx.ellipse(p[0], p[1], Math.max(major, 1), Math.max(minor, 1), -angle, 0, 2 * Math.PI);
}

// The body outline of a robot at (x, y) facing `theta`, in canvas coordinates.
function bodyPath(ctx, view, footprint, x, y, theta) {
  const p = view.toCanvas(x, y);
  ctx.save();
  ctx.translate(p[0], p[1]);
  ctx.rotate(-theta);
  const s = view.scale;
  const back = footprint.back * s;
  const front = footprint.front * s;
  const half = footprint.half_width * s;
  const round = 0.03 * s;
  ctx.beginPath();
  ctx.moveTo(-back + round, -half);
  ctx.lineTo(front - round, -half);
  ctx.quadraticCurveTo(front, -half, front, -half + round);
  ctx.lineTo(front, half - round);
  ctx.quadraticCurveTo(front, half, front - round, half);
  ctx.lineTo(-back + round, half);
  ctx.quadraticCurveTo(-back, half, -back, half - round);
  ctx.lineTo(-back, -half + round);
  ctx.quadraticCurveTo(-back, -half, -back + round, -half);
  ctx.closePath();
  ctx.restore();
}

// Where a robot's body centre is: between its neck and its back.
function bodyCentre(footprint, x, y, theta) {
  const behind = (footprint.front - footprint.back) / 2;
  return [x + behind * Math.cos(theta), y + behind * Math.sin(theta)];
}

function headingLine(ctx, view, footprint, x, y, theta, length) {
  const from = view.toCanvas(x, y);
  const tip = view.toCanvas(x + (footprint.front + length) * Math.cos(theta), y + (footprint.front + length) * Math.sin(theta));
  ctx.beginPath();
  ctx.moveTo(from[0], from[1]);
  ctx.lineTo(tip[0], tip[1]);
}

function drawRobot(ctx, view, replay, robot, followed, showRole) {
  const footprint = replay.meta.footprint;
  const colour = TEAM_COLOURS[robot.id.team];
  const ratio = view.ratio;
  ctx.save();
  ctx.globalAlpha = robot.penalised ? 0.45 : 1;
  if (followed) {
    ctx.beginPath();
    const centre = bodyCentre(footprint, robot.x, robot.y, robot.theta);
    const p = view.toCanvas(centre[0], centre[1]);
    ctx.arc(p[0], p[1], (footprint.back + 0.06) * view.scale * 0.75, 0, 2 * Math.PI);
    ctx.fillStyle = "rgba(255, 236, 120, 0.25)";
    ctx.fill();
    ctx.lineWidth = 2 * ratio;
    ctx.strokeStyle = "#ffec78";
    ctx.stroke();
  }
  bodyPath(ctx, view, footprint, robot.x, robot.y, robot.theta);
  ctx.fillStyle = colour;
  ctx.fill();
  ctx.lineWidth = 1.5 * ratio;
  ctx.strokeStyle = "#0b0b0b";
  ctx.stroke();
  headingLine(ctx, view, footprint, robot.x, robot.y, robot.theta, 0.1);
  ctx.lineWidth = 2.5 * ratio;
  ctx.strokeStyle = "#ffffff";
  ctx.stroke();
  const head = view.toCanvas(robot.x + 0.01 * Math.cos(robot.theta), robot.y + 0.01 * Math.sin(robot.theta));
  ctx.beginPath();
  ctx.arc(head[0], head[1], 0.035 * view.scale, 0, 2 * Math.PI);
  ctx.fillStyle = "#222";
  ctx.fill();
  const centre = bodyCentre(footprint, robot.x, robot.y, robot.theta);
  const p = view.toCanvas(centre[0], centre[1]);
  ctx.font = "bold " + Math.round(Math.max(11, 0.075 * view.scale)) + "px sans-serif";
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 3 * ratio;
  ctx.strokeStyle = "#000";
  ctx.strokeText(String(robot.id.player), p[0], p[1]);
  ctx.fillStyle = "#fff";
  ctx.fillText(String(robot.id.player), p[0], p[1]);
  if (showRole) {
    const label = robot.penalised ? "penalised" : robot.role;
    ctx.font = Math.round(11 * ratio) + "px sans-serif";
    const width = ctx.measureText(label).width + 8 * ratio;
    const below = p[1] + (footprint.back * 0.75 + 0.02) * view.scale + 8 * ratio;
    ctx.fillStyle = "rgba(0, 0, 0, 0.6)";
    ctx.fillRect(p[0] - width / 2, below - 8 * ratio, width, 16 * ratio);
    ctx.fillStyle = TEAM_LIGHT[robot.id.team];
    ctx.fillText(label, p[0], below);
  }
  ctx.restore();
}

function drawBall(ctx, view, field, ball) {
  const p = view.toCanvas(ball.x, ball.y);
  ctx.beginPath();
  ctx.arc(p[0], p[1], Math.max(4 * view.ratio, (field.ball.diameter / 2) * view.scale), 0, 2 * Math.PI);
  ctx.fillStyle = CLASS_COLOURS.orange;
  ctx.fill();
  ctx.lineWidth = 1.5 * view.ratio;
  ctx.strokeStyle = "#3a1a00";
  ctx.stroke();
}

// Where the followed robot's camera points: its field of view across, from its neck along its
// heading turned by the head's pan (the tilt and roll are left out), drawn under the robots.
function drawGaze(ctx, view, replay, robot) {
  const neck = view.toCanvas(robot.x, robot.y);
  const bearing = robot.theta + robot.headPan;
  const half = replay.meta.camera_horizontal_fov / 2;
  ctx.save();
  ctx.beginPath();
  ctx.moveTo(neck[0], neck[1]);
  ctx.arc(neck[0], neck[1], GAZE_REACH * view.scale, -bearing - half, -bearing + half);
  ctx.closePath();
  ctx.fillStyle = "rgba(255, 255, 255, 0.12)";
  ctx.fill();
  ctx.lineWidth = 1 * view.ratio;
  ctx.strokeStyle = "rgba(255, 255, 255, 0.45)";
  ctx.stroke();
  ctx.restore();
}

// The followed robot's uncertainty, drawn under the robots: the heading's wedge and the
// position's ellipse around its believed pose.
function drawBeliefSpread(ctx, view, replay, robot) {
  const belief = robot.belief;
  if (!belief) return;
  const ratio = view.ratio;
  const believed = view.toCanvas(belief.x, belief.y);
  ctx.save();
  const reach = (replay.meta.footprint.front + 0.35) * view.scale;
  const spread = Math.min(Math.PI, SIGMAS * belief.stheta);
  ctx.beginPath();
  ctx.moveTo(believed[0], believed[1]);
  ctx.arc(believed[0], believed[1], reach, -belief.theta - spread, -belief.theta + spread);
  ctx.closePath();
  ctx.fillStyle = "rgba(255, 236, 120, 0.16)";
  ctx.fill();
  covarianceEllipse(ctx, view, belief.x, belief.y, belief.sx, belief.sy, belief.rho);
  ctx.fillStyle = "rgba(255, 236, 120, 0.10)";
  ctx.fill();
  ctx.lineWidth = 2 * ratio;
  ctx.strokeStyle = "#ffec78";
  ctx.stroke();
  ctx.restore();
}

// A robot's believed pose, over the robots: its outline and heading, dashed; for the followed
// robot, a line from where it truly is.
function drawBelief(ctx, view, replay, robot, followed) {
  const belief = robot.belief;
  if (!belief) return;
  const footprint = replay.meta.footprint;
  const colour = followed ? "#ffec78" : TEAM_LIGHT[robot.id.team];
  const ratio = view.ratio;
  ctx.save();
  ctx.setLineDash([4 * ratio, 3 * ratio]);
  ctx.lineWidth = 1.5 * ratio;
  ctx.strokeStyle = colour;
  if (followed) {
    const truth = view.toCanvas(robot.x, robot.y);
    const believed = view.toCanvas(belief.x, belief.y);
    ctx.beginPath();
    ctx.moveTo(truth[0], truth[1]);
    ctx.lineTo(believed[0], believed[1]);
    ctx.stroke();
  }
  bodyPath(ctx, view, footprint, belief.x, belief.y, belief.theta);
  ctx.stroke();
  ctx.setLineDash([]);
  headingLine(ctx, view, footprint, belief.x, belief.y, belief.theta, 0.1);
  ctx.stroke();
  ctx.restore();
}

// A robot's believed ball with its ellipse, drawn under the robots.
function drawBallBelief(ctx, view, robot) {
  const ball = robot.ballBelief;
  if (!ball) return;
  const ratio = view.ratio;
  ctx.save();
  covarianceEllipse(ctx, view, ball.x, ball.y, ball.sx, ball.sy, ball.rho);
  ctx.fillStyle = "rgba(255, 140, 26, 0.10)";
  ctx.fill();
  ctx.setLineDash([4 * ratio, 3 * ratio]);
  ctx.lineWidth = 1.5 * ratio;
  ctx.strokeStyle = CLASS_COLOURS.orange;
  ctx.stroke();
  ctx.setLineDash([]);
  const p = view.toCanvas(ball.x, ball.y);
  ctx.beginPath();
  ctx.arc(p[0], p[1], 5 * ratio, 0, 2 * Math.PI);
  ctx.lineWidth = 2 * ratio;
  ctx.stroke();
  ctx.restore();
}

// The messages sent in the last MESSAGE_FLIGHT seconds, each a dot on its way from its sender to
// each teammate (drawn slower than the network's 0.1 s, to be seen).
function drawMessages(ctx, view, replay, moment) {
  const messages = replay.meta.messages;
  let low = 0;
  let high = messages.length;
  const since = moment.t - MESSAGE_FLIGHT;
  while (low < high) {
    const middle = (low + high) >> 1;
    if (messages[middle][0] < since) low = middle + 1; else high = middle;
  }
  const ratio = view.ratio;
  ctx.save();
  for (let m = low; m < messages.length && messages[m][0] <= moment.t; m++) {
    const message = messages[m];
    const sender = moment.robots[message[1]];
    const progress = (moment.t - message[0]) / MESSAGE_FLIGHT;
    const from = view.toCanvas(sender.x, sender.y);
    for (const receiver of moment.robots) {
      if (receiver === sender || receiver.id.team !== sender.id.team) continue;
      const to = view.toCanvas(receiver.x, receiver.y);
      ctx.beginPath();
      ctx.moveTo(from[0], from[1]);
      ctx.lineTo(to[0], to[1]);
      ctx.lineWidth = 1 * ratio;
      ctx.strokeStyle = "rgba(255, 255, 255, " + (0.25 * (1 - progress)).toFixed(3) + ")";
      ctx.stroke();
      const x = lerp(from[0], to[0], progress);
      const y = lerp(from[1], to[1], progress);
      ctx.beginPath();
      ctx.moveTo(x, y - 5 * ratio);
      ctx.lineTo(x + 5 * ratio, y);
      ctx.lineTo(x, y + 5 * ratio);
      ctx.lineTo(x - 5 * ratio, y);
      ctx.closePath();
      ctx.fillStyle = TEAM_LIGHT[sender.id.team];
      ctx.fill();
      ctx.lineWidth = 1 * ratio;
      ctx.strokeStyle = "#fff";
      ctx.stroke();
    }
  }
  ctx.restore();
}

// The whole picture of `moment`; `options` says whom to follow and what to show.
function drawScene(ctx, view, replay, picture, moment, options) {
  ctx.drawImage(picture, 0, 0);
  const followed = moment.robots[options.follow];
  if (followed && options.supportField) {
    drawSupportField(ctx, view, replay, followed);
  }
  if (followed && options.radial) {
    drawRadialModel(ctx, view, replay, moment, options.follow);
  }
  if (followed) {
    drawGaze(ctx, view, replay, followed);
    drawBeliefSpread(ctx, view, replay, followed);
    drawBallBelief(ctx, view, followed);
  }
  if (options.messages) {
    drawMessages(ctx, view, replay, moment);
  }
  moment.robots.forEach(function (robot, index) {
    drawRobot(ctx, view, replay, robot, index === options.follow, options.roles);
  });
  drawBall(ctx, view, replay.meta.field, moment.ball);
  moment.robots.forEach(function (robot, index) {
    if (options.allBeliefs || index === options.follow) {
      drawBelief(ctx, view, replay, robot, index === options.follow);
    }
  });
  if (followed && options.supportField) {
    drawSupportTarget(ctx, view, followed);
  }
}
