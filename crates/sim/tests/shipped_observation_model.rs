//! The observation model shipped in `config/localization/observations.toml` is what the fit makes of
//! what the vision reports on rendered views. The reports of a few views must agree with it roughly
//! (always run); the exact refit of the shipped number of views renders 4000 of them, so it is ignored in
//! an ordinary run: `cargo test --release -p cmpack-sim --test shipped_observation_model -- --ignored`
//! checks it, and with `CMPACK_WRITE_OBSERVATION_MODEL=1` writes the file anew.

use std::path::PathBuf;

use cmpack_field::Field;
use cmpack_localization::ObservationModel;
use cmpack_sim::localization_eval::LocalizationEvalParameters;
use cmpack_sim::perception::{
    OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, fit_observation_model, fitted_model_file, gather_landmark_reports,
};

fn shipped() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../config/localization/observations.toml")
}

/// 1.4826 times the median absolute value: the deviation of Gaussian errors, robustly.
fn robust_spread(mut errors: Vec<f64>) -> f64 {
    errors.iter_mut().for_each(|error| *error = error.abs());
    errors.sort_by(f64::total_cmp);
    1.4826 * errors[errors.len() / 2]
}

#[test]
fn the_reports_of_a_few_views_agree_with_the_shipped_model() {
    let field = Field::default();
    let samples = gather_landmark_reports(200, 77, &field, &LocalizationEvalParameters::default(), |_| {}).unwrap();
    let shipped = ObservationModel::from_toml_file(&shipped()).unwrap();
    assert_eq!(shipped, ObservationModel::default(), "the built-in model is the shipped one");
    for (name, kind, noise) in
        [("marker", &samples[0], &shipped.marker), ("goal edge", &samples[1], &shipped.goal_edge)]
    {
        let rate = kind.detection_rate();
        assert!((rate - noise.detection_rate).abs() < 0.15, "{name}: detected {rate} against {}", noise.detection_rate);
        let middle: Vec<_> = kind.reports.iter().filter(|report| (1.5..2.5).contains(&report.distance)).collect();
        assert!(middle.len() >= 15, "{name}: {} reports between 1.5 and 2.5 m", middle.len());
        let range = robust_spread(middle.iter().filter_map(|report| report.range).collect());
        let bearing = robust_spread(middle.iter().map(|report| report.bearing).collect());
        let (range_ratio, bearing_ratio) = (range / noise.range.at(2.0), bearing / noise.bearing.at(2.0));
        assert!((0.5..2.0).contains(&range_ratio), "{name}: range spread {range} against {}", noise.range.at(2.0));
        assert!(
            (0.5..2.0).contains(&bearing_ratio),
            "{name}: bearing spread {bearing} against {}",
            noise.bearing.at(2.0)
        );
    }
}

#[test]
#[ignore = "renders 4000 views: run with --release -- --ignored"]
fn the_shipped_model_is_the_fit_of_the_shipped_views() {
    let field = Field::default();
    let parameters = LocalizationEvalParameters::default();
    let samples =
        gather_landmark_reports(OBSERVATION_FIT_FRAMES as usize, OBSERVATION_FIT_SEED, &field, &parameters, |_| {})
            .unwrap();
    let (_, fits) = fit_observation_model(&samples);
    let text = fitted_model_file(OBSERVATION_FIT_FRAMES, OBSERVATION_FIT_SEED, &fits);
    if std::env::var_os("CMPACK_WRITE_OBSERVATION_MODEL").is_some() {
        std::fs::write(shipped(), &text).unwrap();
    }
    assert_eq!(std::fs::read_to_string(shipped()).unwrap(), text);
}
