// The text around the field: the scoreboard (teams, score, half, clock, the latest call), the
// followed robot's numbers, the legend and the list of the referee's calls.

const ORDINAL = ["", "1st", "2nd"];

function setupPanel(replay, seek, follow) {
  const header = replay.meta.header;
  document.getElementById("home-name").textContent = header.home;
  document.getElementById("away-name").textContent = header.away;
  document.getElementById("subtitle").textContent = "seed " + header.seed + ", " + header.perception +
    " perception, " + header.players.length + " robots, 2 x " + header.half_minutes + " min";
  const select = document.getElementById("follow");
  const none = document.createElement("option");
  none.value = "-1";
  none.textContent = "nobody";
  select.appendChild(none);
  replay.players.forEach(function (player) {
    const option = document.createElement("option");
    option.value = String(player.index);
    option.textContent = (player.index + 1) + ": " + player.team + " " + player.player + (player.player === 1 ? " (goalie)" : "");
    select.appendChild(option);
  });
  select.addEventListener("change", function () { follow(Number(select.value)); });
  const list = document.getElementById("events");
  const items = [];
  for (const event of replay.meta.events) {
    const item = document.createElement("li");
    item.textContent = clockText(event.t) + "  " + describeEvent(event);
    if (event.kind === "goal") item.className = "goal";
    item.addEventListener("click", function () { seek(event.t); });
    list.appendChild(item);
    items.push({ item: item, t: event.t, goal: event.kind === "goal" });
  }
  fillLegend();
  return { select: select, items: items, followed: document.getElementById("followed"), shown: "", latest: null };
}

function legendEntry(list, label, paint) {
  const item = document.createElement("li");
  const canvas = document.createElement("canvas");
  canvas.width = 28;
  canvas.height = 16;
  paint(canvas.getContext("2d"));
  item.appendChild(canvas);
  const text = document.createElement("span");
  text.textContent = label;
  item.appendChild(text);
  list.appendChild(item);
}

function fillLegend() {
  const list = document.getElementById("legend");
  const box = function (colour) {
    return function (ctx) { ctx.fillStyle = colour; ctx.fillRect(3, 3, 22, 10); ctx.strokeStyle = "#000"; ctx.strokeRect(3.5, 3.5, 21, 9); };
  };
  legendEntry(list, "home robot: player number, role below, white line its heading", box(TEAM_COLOURS.home));
  legendEntry(list, "away robot", box(TEAM_COLOURS.away));
  legendEntry(list, "penalised robot, faded, on the bench", function (ctx) {
    ctx.globalAlpha = 0.45; box(TEAM_COLOURS.away)(ctx);
  });
  legendEntry(list, "the followed robot (yellow ring)", function (ctx) {
    ctx.beginPath(); ctx.arc(14, 8, 7, 0, 2 * Math.PI); ctx.lineWidth = 2; ctx.strokeStyle = "#ffec78"; ctx.stroke();
  });
  legendEntry(list, "the true ball", function (ctx) {
    ctx.beginPath(); ctx.arc(14, 8, 5, 0, 2 * Math.PI); ctx.fillStyle = CLASS_COLOURS.orange; ctx.fill();
  });
  legendEntry(list, "where its camera points (head pan, field of view)", function (ctx) {
    ctx.beginPath(); ctx.moveTo(3, 8); ctx.arc(3, 8, 24, -0.5, 0.5); ctx.closePath();
    ctx.fillStyle = "rgba(255,255,255,0.12)"; ctx.fill(); ctx.strokeStyle = "rgba(255,255,255,0.45)"; ctx.stroke();
  });
  legendEntry(list, "its believed pose (dashed), 2-sigma ellipse and heading wedge", function (ctx) {
    ctx.beginPath(); ctx.ellipse(14, 8, 12, 6, 0, 0, 2 * Math.PI); ctx.fillStyle = "rgba(255,236,120,0.25)"; ctx.fill();
    ctx.strokeStyle = "#ffec78"; ctx.lineWidth = 2; ctx.stroke();
  });
  legendEntry(list, "its believed ball, 2-sigma ellipse", function (ctx) {
    ctx.beginPath(); ctx.ellipse(14, 8, 11, 6, 0, 0, 2 * Math.PI); ctx.setLineDash([3, 2]); ctx.strokeStyle = CLASS_COLOURS.orange; ctx.lineWidth = 1.5; ctx.stroke();
  });
  legendEntry(list, "the followed supporter's potential field: dark is low, light high", function (ctx) {
    const gradient = ctx.createLinearGradient(3, 0, 25, 0);
    FIELD_RAMP.forEach(function (colour, index) {
      gradient.addColorStop(index / (FIELD_RAMP.length - 1), "rgb(" + colour.join(",") + ")");
    });
    ctx.fillStyle = gradient; ctx.fillRect(3, 3, 22, 10);
  });
  legendEntry(list, "where its plan leads (the field's minimum)", function (ctx) {
    ctx.strokeStyle = PLAN_COLOUR; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(9, 3); ctx.lineTo(19, 13); ctx.moveTo(9, 13); ctx.lineTo(19, 3); ctx.stroke();
  });
  legendEntry(list, "its radial model around it: wall, line, robot, ball, goal", function (ctx) {
    ["wall", "stripe", "red_robot", "ball", "yellow_goal"].forEach(function (kind, index) {
      ctx.beginPath(); ctx.arc(4 + 5 * index, 8, 2.5, 0, 2 * Math.PI); ctx.fillStyle = RADIAL_COLOURS[kind]; ctx.fill();
    });
  });
  legendEntry(list, "team message in flight (drawn over " + MESSAGE_FLIGHT + " s)", function (ctx) {
    ctx.beginPath(); ctx.moveTo(14, 3); ctx.lineTo(19, 8); ctx.lineTo(14, 13); ctx.lineTo(9, 8); ctx.closePath();
    ctx.fillStyle = TEAM_LIGHT.home; ctx.fill(); ctx.strokeStyle = "#fff"; ctx.stroke();
  });
  legendEntry(list, "marker: outer ring is the upper band", function (ctx) {
    ctx.beginPath(); ctx.arc(14, 8, 7, 0, 2 * Math.PI); ctx.fillStyle = CLASS_COLOURS.pink; ctx.fill();
    ctx.beginPath(); ctx.arc(14, 8, 3.5, 0, 2 * Math.PI); ctx.fillStyle = CLASS_COLOURS.yellow; ctx.fill();
  });
  legendEntry(list, "timeline: goal, penalty, half", function (ctx) {
    ctx.beginPath(); ctx.moveTo(7, 12); ctx.lineTo(3, 4); ctx.lineTo(11, 4); ctx.closePath(); ctx.fillStyle = TEAM_COLOURS.home; ctx.fill();
    ctx.fillStyle = TEAM_LIGHT.away; ctx.fillRect(15, 5, 2, 9);
    ctx.fillStyle = "#d0d0d0"; ctx.fillRect(23, 1, 1, 14);
  });
}

// Scrolls the list of calls (and nothing around it) so that `item` is in sight.
function scrollListTo(item) {
  const list = item.parentElement;
  if (item.offsetTop < list.scrollTop) {
    list.scrollTop = item.offsetTop;
  } else if (item.offsetTop + item.offsetHeight > list.scrollTop + list.clientHeight) {
    list.scrollTop = item.offsetTop + item.offsetHeight - list.clientHeight;
  }
}

function formatPose(x, y, theta) {
  return x.toFixed(2) + ", " + y.toFixed(2) + " m, " + Math.round((theta * 180) / Math.PI) + "\u00b0";
}

// Sets the text of the element `id` when it changed (setting it unchanged still costs a layout).
function setText(id, text) {
  const element = document.getElementById(id);
  if (element.textContent !== text) element.textContent = text;
}

// The scoreboard and the followed robot's numbers at `moment`.
function updatePanel(panel, replay, moment, follow) {
  const referee = refereeAt(replay, moment.t);
  const header = replay.meta.header;
  setText("score", referee.score[0] + " - " + referee.score[1]);
  setText("half", referee.finished ? "full time" : (ORDINAL[referee.half] || referee.half) + " half");
  const inHalf = Math.min(moment.t - referee.halfStart, header.half_minutes * 60);
  setText("half-clock", clockText(inHalf) + " / " + clockText(header.half_minutes * 60));
  setText("match-time", "match time " + moment.t.toFixed(1) + " s");
  const banner = document.getElementById("banner");
  const last = referee.lastCall;
  const recent = last && moment.t - last.t < 4;
  setText("banner", recent ? describeEvent(last) : "");
  const kind = recent ? last.kind : "";
  if (banner.className !== kind) banner.className = kind;
  let latest = null;
  for (const entry of panel.items) {
    const future = entry.t > moment.t + 1e-9;
    const name = (entry.goal ? "goal" : "") + (future ? " future" : "");
    if (entry.item.className !== name) entry.item.className = name;
    if (!future) latest = entry;
  }
  if (latest !== panel.latest) {
    panel.latest = latest;
    if (latest) scrollListTo(latest.item);
  }
  const robot = moment.robots[follow];
  const rows = [];
  if (robot) {
    rows.push(["role", robot.penalised ? "penalised" : robot.role]);
    rows.push(["true pose", formatPose(robot.x, robot.y, robot.theta)]);
    const belief = robot.belief;
    if (belief) {
      rows.push(["believed", formatPose(belief.x, belief.y, belief.theta)]);
      const error = Math.hypot(belief.x - robot.x, belief.y - robot.y);
      rows.push(["error", error.toFixed(2) + " m, " + Math.round((Math.abs(lerpAngle(0, belief.theta - robot.theta, 1)) * 180) / Math.PI) + "\u00b0"]);
      rows.push(["deviation", belief.sx.toFixed(2) + " x " + belief.sy.toFixed(2) + " m, " + Math.round((belief.stheta * 180) / Math.PI) + "\u00b0"]);
    } else {
      rows.push(["believed", "no belief yet"]);
    }
    rows.push(["head pan", Math.round((robot.headPan * 180) / Math.PI) + "\u00b0"]);
    rows.push(["plan leads to", robot.support ? robot.support.x.toFixed(2) + ", " + robot.support.y.toFixed(2) + " m" : "no supporter's plan"]);
    rows.push(["radial model", radialPointsAt(replay.radial, follow, moment.frame).length + " points"]);
    rows.push(["sees ball", robot.seesBall ? "yes" : "no"]);
    const ball = robot.ballBelief;
    rows.push(["ball error", ball ? Math.hypot(ball.x - moment.ball.x, ball.y - moment.ball.y).toFixed(2) + " m" : "no ball belief"]);
  }
  const shown = JSON.stringify(rows);
  if (shown !== panel.shown) {
    panel.followed.replaceChildren();
    for (const row of rows) {
      const term = document.createElement("dt");
      term.textContent = row[0];
      const value = document.createElement("dd");
      value.textContent = row[1];
      panel.followed.append(term, value);
    }
    panel.shown = shown;
  }
}
