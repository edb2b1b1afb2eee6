// The timeline under the field: the match from its first frame to its last, the halves, the goals
// (a flag in the scoring team's colour) and the penalties (a tick in the penalised team's
// colour), the time played, and the cursor; click or drag to seek.

function makeTimeline(canvas, replay, seek) {
  const timeline = { canvas: canvas, replay: replay, width: 0, height: 0, ratio: 1, marks: null };
  const start = replay.times[0] / 1000;
  const span = Math.max(replay.duration - start, 1e-3);
  const pad = 10;
  timeline.xOf = function (t) {
    return pad * this.ratio + ((t - start) / span) * (this.width - 2 * pad * this.ratio);
  };
  timeline.timeOf = function (clientX) {
    const rect = canvas.getBoundingClientRect();
    const x = (clientX - rect.left) * this.ratio;
    const f = (x - pad * this.ratio) / (this.width - 2 * pad * this.ratio);
    return start + Math.min(Math.max(f, 0), 1) * span;
  };
  let dragging = false;
  canvas.addEventListener("pointerdown", function (event) {
    dragging = true;
    canvas.setPointerCapture(event.pointerId);
    seek(timeline.timeOf(event.clientX));
  });
  canvas.addEventListener("pointermove", function (event) {
    if (dragging) seek(timeline.timeOf(event.clientX));
    const t = timeline.timeOf(event.clientX);
    const near = replay.meta.events.filter(function (e) {
      return Math.abs(timeline.xOf(e.t) - timeline.xOf(t)) < 4 * timeline.ratio && e.kind !== "returned";
    });
    canvas.title = clockText(t) + (near.length ? "  " + near.map(describeEvent).join("; ") : "");
  });
  canvas.addEventListener("pointerup", function () { dragging = false; });
  return timeline;
}

function resizeTimeline(timeline) {
  const ratio = window.devicePixelRatio || 1;
  const rect = timeline.canvas.getBoundingClientRect();
  timeline.ratio = ratio;
  timeline.width = Math.max(1, Math.round(rect.width * ratio));
  timeline.height = Math.max(1, Math.round(rect.height * ratio));
  timeline.canvas.width = timeline.width;
  timeline.canvas.height = timeline.height;
  drawTimelineMarks(timeline);
}

// The marks, drawn once a size into an offscreen canvas: the track, the halves, the goals and
// the penalties.
function drawTimelineMarks(timeline) {
  const marks = document.createElement("canvas");
  marks.width = timeline.width;
  marks.height = timeline.height;
  const ctx = marks.getContext("2d");
  const r = timeline.ratio;
  const h = timeline.height;
  const replay = timeline.replay;
  const mid = h / 2;
  const first = timeline.xOf(replay.times[0] / 1000);
  ctx.fillStyle = "#3a3f45";
  ctx.fillRect(first, mid - 3 * r, timeline.xOf(replay.duration) - first, 6 * r);
  for (const event of replay.meta.events) {
    const x = timeline.xOf(event.t);
    if (event.kind === "half_started" || event.kind === "half_ended") {
      ctx.fillStyle = "#d0d0d0";
      ctx.fillRect(x - 0.5 * r, 2 * r, 1 * r, h - 4 * r);
    } else if (event.kind === "penalty") {
      ctx.fillStyle = TEAM_LIGHT[event.team];
      ctx.fillRect(x - 1 * r, mid + 4 * r, 2 * r, 8 * r);
    }
  }
  for (const goal of replay.goals) {
    const x = timeline.xOf(goal.t);
    ctx.fillStyle = TEAM_COLOURS[goal.team];
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 1 * r;
    ctx.beginPath();
    ctx.moveTo(x, mid - 2 * r);
    ctx.lineTo(x - 6 * r, mid - 14 * r);
    ctx.lineTo(x + 6 * r, mid - 14 * r);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
  }
  timeline.marks = marks;
}

// The timeline at `t`: the marks, the time played and the cursor.
function drawTimeline(timeline, t) {
  const ctx = timeline.canvas.getContext("2d");
  const r = timeline.ratio;
  const h = timeline.height;
  const mid = h / 2;
  const first = timeline.xOf(timeline.replay.times[0] / 1000);
  const x = timeline.xOf(t);
  ctx.clearRect(0, 0, timeline.width, h);
  ctx.fillStyle = "#9aa0a6";
  ctx.fillRect(first, mid - 3 * r, x - first, 6 * r);
  ctx.drawImage(timeline.marks, 0, 0);
  ctx.fillStyle = "#ffec78";
  ctx.fillRect(x - 1.5 * r, 1 * r, 3 * r, h - 2 * r);
}
