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

use cmpack_field::Field;
use cmpack_sim::physics::PhysicsParameters;
use cmpack_sim::referee::{EventKind, TeamSide};
use cmpack_sim::replay::{Replay, ReplayHeader};
use cmpack_sim::simulated_match::{MatchFrame, MatchSetup, Perception, RobotFrame, SimulatedMatch};
use headless_chromium::page_reading::{canvas_box, count_pixels, find_the_carpet, is_carpet, probe};
use headless_chromium::replay_page::replay_page;
use headless_chromium::{WINDOW, chromium, run};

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
    let ids = game.players().map(|player| player.id()).collect();
    let header = ReplayHeader::current("chasers", "chasers", 1, "modelled", 10.0, ids);
    Replay { header, record: game.record().clone(), players: game.player_stats() }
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

/// Checks `screenshot` against `frame`: the carpet to scale, each robot's body in its team's
/// colour where the replay puts it, the ball orange, an empty spot of carpet green.
fn check_the_drawing(screenshot: &Path, canvas: [f64; 4], frame: &MatchFrame) {
    let screenshot = image::open(screenshot).unwrap().to_rgba8();
    assert_eq!((screenshot.width(), screenshot.height()), WINDOW);
    let (centre, scale) = find_the_carpet(&screenshot, &Field::default(), canvas);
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
fn check_the_followed_ring(screenshot: &Path, canvas: [f64; 4], robot: &RobotFrame) {
    let screenshot = image::open(screenshot).unwrap().to_rgba8();
    let (centre, scale) = find_the_carpet(&screenshot, &Field::default(), canvas);
    let truth = &robot.truth;
    let body = [centre[0] + truth.x * scale, centre[1] - truth.y * scale];
    let ring = count_pixels(&screenshot, body, 0.2 * scale, |[r, g, b]| r > 230 && g > 210 && (90..170).contains(&b));
    assert!(ring >= 20, "the followed robot's ring at {body:?}: {ring} pixels");
}

#[test]
fn the_page_draws_the_match_seeks_to_the_goal_and_logs_nothing() {
    let Some(browser) = chromium("the_page_draws_the_match_seeks_to_the_goal_and_logs_nothing") else { return };
    let directory = tempfile::tempdir().unwrap();
    let replay = short_match();
    let goal = replay.record.events.iter().find(|event| event.kind == EventKind::Goal).copied().expect("a goal");
    let page = replay_page(&replay, directory.path(), "short");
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
    let canvas = canvas_box(&shown);
    check_the_drawing(&screenshot, canvas, frame);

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
    check_the_drawing(&goal_shot, canvas, goal_frame);
    assert_eq!(shown["follow"], 0, "follow=1 is the header's first robot: {shown}");
    check_the_followed_ring(&goal_shot, canvas, &goal_frame.robots[0]);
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
