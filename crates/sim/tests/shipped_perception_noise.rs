//! The perception noise shipped in `config/sim/perception.toml` is the built-in default and what
//! the fit makes of what the vision reports on rendered game views. The sightings and reports of a
//! few views must agree with it roughly (always run); the exact refit of the shipped number of views
//! renders 12000 of them, so it is ignored in an ordinary run:
//! `cargo test --release -p cmpack-sim --test shipped_perception_noise -- --ignored` checks it, and
//! with `CMPACK_WRITE_PERCEPTION_NOISE=1` writes the file anew.

use std::path::PathBuf;

use cmpack_field::Field;
use cmpack_sim::perception::{
    PERCEPTION_FIT_FRAMES, PERCEPTION_FIT_SEED, PerceptionNoise, fit_perception_noise, fitted_perception_file,
    gather_object_reports,
};

fn shipped() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/sim/perception.toml")
}

#[test]
fn the_shipped_file_holds_the_defaults_and_a_few_views_agree_with_it() {
    let shipped_noise = PerceptionNoise::from_toml_file(&shipped()).unwrap();
    assert_eq!(shipped_noise, PerceptionNoise::default(), "the built-in noise is the shipped one");
    let samples = gather_object_reports(300, 77, &Field::default(), |_| {}).unwrap();
    for (name, kind, noise) in
        [("ball", &samples[0], &shipped_noise.ball), ("robot", &samples[1], &shipped_noise.robot)]
    {
        let within = kind.within(noise.max_range);
        assert!(within.sightings.len() >= 50, "{name}: {} sightings", within.sightings.len());
        let rate = within.detection_rate();
        assert!((rate - noise.detection_rate).abs() < 0.15, "{name}: detected {rate} against {}", noise.detection_rate);
    }
}

#[test]
#[ignore = "renders 12000 views: run with --release -- --ignored"]
fn the_shipped_noise_is_the_fit_of_the_shipped_views() {
    let samples =
        gather_object_reports(PERCEPTION_FIT_FRAMES as usize, PERCEPTION_FIT_SEED, &Field::default(), |_| {}).unwrap();
    let (_, fits) = fit_perception_noise(&samples);
    let text = fitted_perception_file(PERCEPTION_FIT_FRAMES, PERCEPTION_FIT_SEED, &fits);
    if std::env::var_os("CMPACK_WRITE_PERCEPTION_NOISE").is_some() {
        std::fs::write(shipped(), &text).unwrap();
    }
    assert_eq!(std::fs::read_to_string(shipped()).unwrap(), text);
}
