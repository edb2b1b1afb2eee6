//! `cmpack view` in a real headless Chromium: a short simulated match (two a side, until the
//! first goal and a little after) is written as a replay, then as a page; the page, opened from a
//! file:// URL with no network, draws the field and the robots (pixels of each team's colour where
//! the replay puts each robot, faded on the bench when penalised, the ball's orange where the ball
//! is, the carpet's green where nothing is), seeks to the goal and shows the score, rings the
//! followed robot, and logs nothing to its console (while a page with broken data logs why it
//! cannot show the match). The screenshots are kept in the target's temporary folder
//! (`target/tmp/view_page_*.png`).

mod headless_chromium;

use std::path::Path;
use std::process::Command;

use cmpack_field::Field;
use cmpack_sim::physics::PhysicsParameters;
use cmpack_sim::referee::{EventKind, TeamSide};
use cmpack_sim::replay::{Replay, ReplayHeader, write_replay};
use cmpack_sim::simulated_match::{MatchFrame, MatchSetup, Perception, RobotFrame, SimulatedMatch};
use headless_chromium::{Run, WINDOW, chromium, run};
use serde_json::Value;

/// The match: two a side; after 2.5 s the away robots are picked up (penalised, off the field),
/// so that the home chaser, alone, scores; it ends 3 s after the goal.
fn short_match() -> Replay {
    let players = vec![(TeamSide::Home, 1), (TeamSide::Home, 2), (TeamSide::Away, 1), (TeamSide::Away, 2)];
    let mut setup = MatchSetup::with_players(players, 1);
    setup.perception = Perception::modelled();
    let mut game = SimulatedMatch::new(setup).unwrap();
    game.play(2.5, |_| {}).unwrap();
    game.pick_up(TeamSide::Away, 1);
    game.pick_up(TeamSide::Away, 2);
    while game.time() < 60.0 && !game.goal_scored() {
        game.step().unwrap();
    }
    let until = game.time() + 3.0;
    game.play(until, |_| {}).unwrap();
    let ids = game.players().iter().map(|player| player.id()).collect();
    let header = ReplayHeader::current("chasers", "chasers", 1, "modelled", 10.0, ids);
    Replay { header, record: game.record().clone(), players: game.player_stats() }
}

/// The JSON the page writes into its probe element, from a `--dump-dom` run; a page that wrote
/// none (it never drew) fails with its console.
fn probe(run: &Run) -> Value {
    let dom = &run.stdout;
    let start = dom.find("<pre id=\"cmpack-probe\"").expect("the probe element");
    let text = &dom[start..];
    let (open, close) = (text.find('>').unwrap() + 1, text.find("</pre>").unwrap());
    let json = ["&lt;", "&gt;", "&quot;", "&amp;"]
        .into_iter()
        .zip(["<", ">", "\"", "&"])
        .fold(text[open..close].to_owned(), |json, (reference, character)| json.replace(reference, character));
    assert!(!json.is_empty(), "the page wrote no probe: it never drew; its console: {:?}", run.console);
    serde_json::from_str(&json).unwrap()
}

/// Pixels of `screenshot` within `radius` CSS pixels of `centre` that `matches`.
fn count_pixels(
    screenshot: &image::RgbaImage,
    centre: [f64; 2],
    radius: f64,
    matches: impl Fn([u8; 3]) -> bool,
) -> usize {
    let mut count = 0;
    let (x0, y0) = (centre[0].round() as i64, centre[1].round() as i64);
    let reach = radius.ceil() as i64;
    for y in y0 - reach..=y0 + reach {
        for x in x0 - reach..=x0 + reach {
            let inside = ((x - x0).pow(2) + (y - y0).pow(2)) as f64 <= radius * radius;
            if inside && x >= 0 && y >= 0 && (x as u32) < screenshot.width() && (y as u32) < screenshot.height() {
                let [r, g, b, _] = screenshot.get_pixel(x as u32, y as u32).0;
                count += usize::from(matches([r, g, b]));
            }
        }
    }
    count
}

fn is_red([r, g, b]: [u8; 3]) -> bool {
    r > 170 && g < 90 && b < 110
}

fn is_blue([r, g, b]: [u8; 3]) -> bool {
    b > 170 && r < 90 && g < 140
}

/// A penalised robot's red, drawn faded over the dark surround of its bench.
fn is_faded_red([r, g, b]: [u8; 3]) -> bool {
    r > 95 && r > g.saturating_add(50) && r > b.saturating_add(40)
}

/// A penalised robot's blue, faded.
fn is_faded_blue([r, g, b]: [u8; 3]) -> bool {
    b > 100 && b > r.saturating_add(60) && b > g.saturating_add(35)
}

fn is_orange([r, g, b]: [u8; 3]) -> bool {
    r > 200 && (100..190).contains(&g) && b < 90
}

fn is_carpet([r, g, b]: [u8; 3]) -> bool {
    g > 110 && r < 110 && b < 110
}

/// Where the screenshot's carpet is: its centre and pixels per metre, from the box of its green
/// pixels. The wall drawn over the carpet's edge hides the same strip `inset` on every side, so
/// the box is `scale (length - 2 inset)` by `scale (width - 2 inset)`, which gives both.
fn find_the_carpet(screenshot: &image::RgbaImage, field: &Field) -> ([f64; 2], f64) {
    let (mut left, mut right, mut top, mut bottom) = (u32::MAX, 0, u32::MAX, 0);
    for (x, y, pixel) in screenshot.enumerate_pixels() {
        if is_carpet([pixel[0], pixel[1], pixel[2]]) {
            (left, right, top, bottom) = (left.min(x), right.max(x), top.min(y), bottom.max(y));
        }
    }
    assert!(left < right && top < bottom, "no carpet in the screenshot");
    let (across, down) = ((right - left + 1) as f64, (bottom - top + 1) as f64);
    let scale = (across - down) / (field.carpet.length - field.carpet.width);
    let inset = (field.carpet.length - across / scale) / 2.0;
    assert!((0.0..0.05).contains(&inset), "the carpet is drawn to scale: {across} x {down} px, inset {inset} m");
    ([(left + right) as f64 / 2.0 + 0.5, (top + bottom) as f64 / 2.0 + 0.5], scale)
}

/// Checks `screenshot` against `frame`: the carpet to scale, each robot's body in its team's
/// colour where the replay puts it, the ball orange, an empty spot of carpet green.
fn check_the_drawing(screenshot: &Path, frame: &MatchFrame) {
    let screenshot = image::open(screenshot).unwrap().to_rgba8();
    assert_eq!((screenshot.width(), screenshot.height()), WINDOW);
    let (centre, scale) = find_the_carpet(&screenshot, &Field::default());
    assert!(scale > 100.0, "the field fills the stage: {scale} px/m");
    let on_page = |x: f64, y: f64| [centre[0] + x * scale, centre[1] - y * scale];
    let physics = PhysicsParameters::default();
    let behind = (physics.robot_front - physics.robot_back) / 2.0;
    for robot in &frame.robots {
        let truth = &robot.truth;
        let body = on_page(truth.x + behind * truth.theta.cos(), truth.y + behind * truth.theta.sin());
        let colour = match (truth.team, truth.penalised) {
            (TeamSide::Home, false) => is_red,
            (TeamSide::Away, false) => is_blue,
            (TeamSide::Home, true) => is_faded_red,
            (TeamSide::Away, true) => is_faded_blue,
        };
        let found = count_pixels(&screenshot, body, 0.06 * scale, colour);
        assert!(found >= 40, "{:?} {} at {body:?}: {found} pixels of its colour", truth.team, truth.player);
    }
    let ball = on_page(frame.ball[0], frame.ball[1]);
    let orange = count_pixels(&screenshot, ball, 0.03 * scale, is_orange);
    assert!(orange >= 10, "the ball at {ball:?}: {orange} orange pixels");
    // Off the lines: between the centre circle and the penalty areas, inside the side walls.
    let empty = (-8..=8)
        .flat_map(|i| (-5..=5).map(move |j| (i as f64 * 0.2, j as f64 * 0.2)))
        .find(|&(x, y)| {
            let clear = |px: f64, py: f64| (px - x).hypot(py - y) > 0.5;
            frame.robots.iter().all(|robot| clear(robot.truth.x, robot.truth.y))
                && clear(frame.ball[0], frame.ball[1])
                && (0.35..1.6).contains(&x.abs())
                && y.abs() < 1.2
        })
        .expect("an empty spot");
    let carpet = count_pixels(&screenshot, on_page(empty.0, empty.1), 5.0, is_carpet);
    assert!(carpet >= 60, "the carpet at {empty:?}: {carpet} green pixels");
}

/// The followed robot's yellow ring, around its body in `screenshot`.
fn check_the_followed_ring(screenshot: &Path, robot: &RobotFrame) {
    let screenshot = image::open(screenshot).unwrap().to_rgba8();
    let (centre, scale) = find_the_carpet(&screenshot, &Field::default());
    let truth = &robot.truth;
    let body = [centre[0] + truth.x * scale, centre[1] - truth.y * scale];
    let ring = count_pixels(&screenshot, body, 0.2 * scale, |[r, g, b]| r > 230 && g > 210 && (90..170).contains(&b));
    assert!(ring >= 20, "the followed robot's ring at {body:?}: {ring} pixels");
}

#[test]
fn the_page_draws_the_match_seeks_to_the_goal_and_logs_nothing() {
    let Some(browser) = chromium("the_page_draws_the_match_seeks_to_the_goal_and_logs_nothing") else { return };
    let directory = tempfile::tempdir().unwrap();
    let (replay_path, page) = (directory.path().join("short.replay"), directory.path().join("short.html"));
    let replay = short_match();
    let goal = replay.record.events.iter().find(|event| event.kind == EventKind::Goal).copied().expect("a goal");
    let mut bytes = Vec::new();
    write_replay(&mut bytes, &replay).unwrap();
    std::fs::write(&replay_path, bytes).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_cmpack"))
        .args(["view", replay_path.to_str().unwrap(), "-o", page.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let html = std::fs::read_to_string(&page).unwrap();
    for outside in ["http:", "https:", " src=", "<link", "@import", "url("] {
        assert!(!html.contains(outside), "the page refers to something outside it: {outside}");
    }

    let shots = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let frame = &replay.record.frames[40];
    let fragment = format!("t={}&play=0&probe", frame.t);
    let first = run(&browser, &page, &fragment, "--dump-dom");
    let shown = probe(&first);
    assert_eq!(shown["frame"], 40, "{shown}");
    assert_eq!(shown["errors"].as_array().map(Vec::len), Some(0), "{shown}");
    let screenshot = shots.join("view_page_frame.png");
    let drawn = run(&browser, &page, &fragment, &format!("--screenshot={}", screenshot.display()));
    check_the_drawing(&screenshot, frame);

    let at_goal = run(&browser, &page, "goal=1&play=0&probe&follow=1", "--dump-dom");
    let shown = probe(&at_goal);
    assert!((shown["t"].as_f64().unwrap() - goal.t).abs() < 1e-6, "seeks to the goal at {}: {shown}", goal.t);
    let score = if goal.team == Some(TeamSide::Home) { "1 - 0" } else { "0 - 1" };
    assert_eq!(shown["score_text"], score, "{shown}");
    let goal_shot = shots.join("view_page_goal.png");
    let at_goal_drawn =
        run(&browser, &page, "goal=1&play=0&follow=1", &format!("--screenshot={}", goal_shot.display()));
    // The goal falls on a frame, so the page draws that frame as it is, not blended with the next.
    assert_eq!(shown["frame_time"], shown["t"], "{shown}");
    let goal_frame = &replay.record.frames[shown["frame"].as_u64().unwrap() as usize];
    assert!(goal_frame.robots.iter().any(|robot| robot.truth.penalised), "the away robots are on the bench");
    check_the_drawing(&goal_shot, goal_frame);
    assert_eq!(shown["follow"], 0, "follow=1 is the header's first robot: {shown}");
    check_the_followed_ring(&goal_shot, &goal_frame.robots[0]);
    for console in [first.console, drawn.console, at_goal.console, at_goal_drawn.console] {
        assert!(console.is_empty(), "the page's console: {console:?}");
    }

    // A page whose tracks inflate to nothing (zlib of no bytes) says why on its console: the
    // console is where the checks above would see any fault.
    let opening = "id=\"cmpack-tracks\">";
    let start = html.find(opening).unwrap() + opening.len();
    let end = start + html[start..].find("</script>").unwrap();
    let broken = directory.path().join("broken.html");
    std::fs::write(&broken, format!("{}eJwDAAAAAAE={}", &html[..start], &html[end..])).unwrap();
    let failed = run(&browser, &broken, "play=0", "--dump-dom");
    assert!(
        failed.console.iter().any(|line| line.contains("cmpack viewer: the page's tracks hold 0 bytes")),
        "{:?}",
        failed.console
    );
    eprintln!("screenshots: {} and {}", screenshot.display(), goal_shot.display());
}
