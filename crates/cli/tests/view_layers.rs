//! The followed robot's layers in `cmpack view`, in a real headless Chromium: a short match of
//! the CMPack team on rendered frames is written as a page; following a supporter, the page
//! shades the potential field its plan was made over (dark where the plan leads, light by the
//! side walls) and marks the target, and draws the radial model's points where the record puts
//! them around the robot; with both layers off, none of it is there. The recorded robot's camera
//! shows each frame's colour classes with a box round the ball it saw. The screenshots are kept in
//! the target's temporary folder (`target/tmp/view_layers_*.png`).

mod headless_chromium;

use std::path::Path;

use cmpack_behavior::GameState;
use cmpack_field::Field;
use cmpack_sim::referee::TeamSide;
use cmpack_sim::replay::{Replay, ReplayHeader};
use cmpack_sim::simulated_match::{MatchSetup, Perception, PlayerId, SimulatedMatch, TeamPlay};
use headless_chromium::page_reading::{canvas_box, count_pixels, find_the_carpet, probe};
use headless_chromium::replay_page::replay_page;
use headless_chromium::{chromium, run};

/// Four CMPack robots against two chasers, every camera frame rendered, for 8 s of play, home 3's
/// camera recorded.
fn short_match() -> Replay {
    let players = (1..=4).map(|player| (TeamSide::Home, player)).chain((1..=2).map(|player| (TeamSide::Away, player)));
    let mut setup = MatchSetup::with_players(players.collect(), 3);
    setup.teams = [TeamPlay::Cmpack, TeamPlay::Chasers];
    setup.perception = Perception::Rendered;
    setup.record_camera = Some(PlayerId { team: TeamSide::Home, player: 3 });
    let mut game = SimulatedMatch::new(setup).unwrap();
    while game.referee().state() != GameState::Playing {
        game.step().unwrap();
    }
    let until = game.time() + 8.0;
    game.play(until, |_| {}).unwrap();
    let ids = game.players().map(|player| player.id()).collect();
    let header = ReplayHeader::current("cmpack", "chasers", 3, "rendered", 10.0, ids)
        .with_potential_fields(game.setup().potential);
    Replay { header, record: game.record().clone(), players: game.player_stats() }
}

fn brightness(pixel: &image::Rgba<u8>) -> f64 {
    f64::from(pixel[0]) + f64::from(pixel[1]) + f64::from(pixel[2])
}

/// The mean brightness of `screenshot` in the ring from `inner` to `outer` pixels round `centre`.
fn ring_brightness(screenshot: &image::RgbaImage, centre: [f64; 2], inner: f64, outer: f64) -> f64 {
    let (mut sum, mut count) = (0.0, 0);
    for (x, y, pixel) in screenshot.enumerate_pixels() {
        let distance = (f64::from(x) + 0.5 - centre[0]).hypot(f64::from(y) + 0.5 - centre[1]);
        if (inner..outer).contains(&distance) {
            sum += brightness(pixel);
            count += 1;
        }
    }
    sum / f64::from(count.max(1))
}

fn is_plan_yellow([r, g, b]: [u8; 3]) -> bool {
    r > 230 && g > 210 && (90..170).contains(&b)
}

#[test]
fn a_followed_supporter_shows_its_field_its_target_and_its_radial_model() {
    let Some(browser) = chromium("a_followed_supporter_shows_its_field_its_target_and_its_radial_model") else {
        return;
    };
    let directory = tempfile::tempdir().unwrap();
    let replay = short_match();
    let page = replay_page(&replay, directory.path(), "layers");

    // A late frame where a supporter has a plan and its radial model remembers walls.
    let (index, robot, frame) = replay
        .record
        .frames
        .iter()
        .enumerate()
        .rev()
        .find_map(|(index, frame)| {
            let supporter = frame.robots.iter().position(|robot| {
                robot.support.is_some()
                    && robot
                        .radial
                        .as_ref()
                        .is_some_and(|radial| radial.points_in_robot.get("wall").is_some_and(|wall| wall.len() >= 8))
            })?;
            Some((index, supporter, frame))
        })
        .expect("a supporter with a plan and a radial model of walls");
    let shots = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let shot = |name: &str, layers: &str| {
        let path = shots.join(format!("view_layers_{name}.png"));
        let fragment = format!("t={}&play=0&follow={}&{layers}", frame.t, robot + 1);
        let drawn = run(&browser, &page, &fragment, &format!("--screenshot={}", path.display()));
        assert!(drawn.console.is_empty(), "the page's console: {:?}", drawn.console);
        image::open(&path).unwrap().to_rgba8()
    };
    let shown = probe(&run(&browser, &page, &format!("t={}&play=0&follow={}&probe", frame.t, robot + 1), "--dump-dom"));
    assert_eq!(shown["frame"], index, "{shown}");
    let canvas = canvas_box(&shown);
    let (plain, field, radial) =
        (shot("plain", "field=0&radial=0"), shot("field", "field=1&radial=0"), shot("radial", "field=0&radial=1"));
    let (centre, scale) = find_the_carpet(&plain, &Field::default(), canvas);
    let on_page = |x: f64, y: f64| [centre[0] + x * scale, centre[1] - y * scale];

    // The field: most of the carpet shaded; darker round the target than by the side walls.
    let changed =
        plain.pixels().zip(field.pixels()).filter(|(a, b)| (brightness(a) - brightness(b)).abs() > 30.0).count();
    let carpet_pixels = (4.4 * 2.9 * 0.8) * scale * scale;
    assert!(changed as f64 > 0.5 * carpet_pixels, "{changed} pixels shaded of about {carpet_pixels:.0} on the carpet");
    let support = frame.robots[robot].support.as_ref().unwrap();
    let target = on_page(support.target[0], support.target[1]);
    let near_target = ring_brightness(&field, target, 12.0, 0.15 * scale);
    let by_the_walls =
        [on_page(0.0, 1.3), on_page(0.0, -1.3)].map(|wall| ring_brightness(&field, wall, 0.0, 0.08 * scale));
    assert!(
        by_the_walls.iter().all(|&wall| wall > near_target + 60.0),
        "target {near_target:.0}, walls {by_the_walls:?}"
    );
    let cross = |screenshot: &image::RgbaImage| count_pixels(screenshot, target, 8.0, is_plan_yellow);
    assert!(
        cross(&field) >= 10 && cross(&plain) == 0,
        "the target's cross: {} with the field, {} without",
        cross(&field),
        cross(&plain)
    );

    // The radial model: its wall points drawn round the robot's true pose, and not without it.
    let truth = &frame.robots[robot].truth;
    let (cos, sin) = (truth.theta.cos(), truth.theta.sin());
    let walls = &frame.robots[robot].radial.as_ref().unwrap().points_in_robot["wall"];
    // A point is drawn when the picture there differs from the one without the layer (the wall
    // itself is white: the point's dark rim is what shows).
    let drawn_at = |[x, y]: [f64; 2]| {
        // Where the page puts it: at its 5 degree bin's centre, its distance in 2 cm steps.
        let bin = (y.atan2(x) / 5f64.to_radians()).round() * 5f64.to_radians();
        let distance = (x.hypot(y) / 0.02).round() * 0.02;
        let (x, y) = (distance * bin.cos(), distance * bin.sin());
        let at = on_page(truth.x + cos * x - sin * y, truth.y + sin * x + cos * y);
        let (column, row) = (at[0].round() as i64, at[1].round() as i64);
        (-4..=4).flat_map(|dy| (-4..=4).map(move |dx| (column + dx, row + dy))).any(|(x, y)| {
            let inside = x >= 0 && y >= 0 && (x as u32) < plain.width() && (y as u32) < plain.height();
            inside
                && (brightness(radial.get_pixel(x as u32, y as u32)) - brightness(plain.get_pixel(x as u32, y as u32)))
                    .abs()
                    > 60.0
        })
    };
    let shown_points = walls.iter().filter(|&&point| drawn_at(point)).count();
    assert!(shown_points * 10 >= walls.len() * 8, "{shown_points} of {} wall points drawn", walls.len());
    let unchanged = plain.pixels().zip(radial.pixels()).filter(|(a, b)| a == b).count();
    assert!(unchanged as f64 > 0.9 * f64::from(plain.width() * plain.height()), "only the points differ");
}

#[test]
fn the_recorded_camera_shows_its_colour_classes_and_the_ball_it_saw() {
    let Some(browser) = chromium("the_recorded_camera_shows_its_colour_classes_and_the_ball_it_saw") else { return };
    let directory = tempfile::tempdir().unwrap();
    let replay = short_match();
    let page = replay_page(&replay, directory.path(), "camera");
    let camera = &replay.record.camera;
    assert!(camera.len() as f64 > 0.9 * 8.0 * 25.0, "{} camera frames in 8 s", camera.len());
    let (number, view) = camera
        .iter()
        .enumerate()
        .rev()
        .find(|(_, view)| view.percepts.iter().any(|percept| percept.kind == "ball"))
        .expect("a frame that saw the ball");
    let fragment = format!("t={}&play=0&probe", view.t);
    let shown = probe(&run(&browser, &page, &fragment, "--dump-dom"));
    assert_eq!(shown["camera"]["shown"], number, "{shown}");
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("view_layers_camera.png");
    let drawn = run(&browser, &page, &fragment, &format!("--screenshot={}", path.display()));
    assert!(drawn.console.is_empty(), "the page's console: {:?}", drawn.console);
    let screenshot = image::open(&path).unwrap().to_rgba8();
    let at = |key: &str| shown["camera"][key].as_f64().unwrap();
    let (left, top, width, height) = (at("left"), at("top"), at("width"), at("height"));
    let scale = width / f64::from(view.width);
    // The green class's share of the frame, as the record has it and as the page shows it.
    let green = 5;
    let recorded: u32 = view.class_runs.iter().filter(|(class, _)| *class == green).map(|(_, length)| length).sum();
    let recorded = f64::from(recorded) / f64::from(u32::from(view.width) * u32::from(view.height));
    let shown_green =
        count_pixels(&screenshot, [left + width / 2.0, top + height / 2.0], width.hypot(height), |colour| {
            colour == [35, 150, 70]
        });
    let shown_green = shown_green as f64 / (width * height);
    assert!((shown_green - recorded).abs() < 0.05, "green: {shown_green:.3} of the canvas, {recorded:.3} of the frame");
    let ball = view.percepts.iter().find(|percept| percept.kind == "ball").unwrap();
    let [x1, y1, x2, _] = ball.bounds.map(f64::from);
    let edge = [left + (x1 + x2 + 1.0) / 2.0 * scale, top + y1 * scale];
    let box_pixels = count_pixels(&screenshot, edge, 4.0, |[r, g, b]| r > 230 && (110..170).contains(&g) && b < 60);
    assert!(box_pixels >= 3, "the ball's box at its top edge {edge:?}: {box_pixels} pixels");
}
