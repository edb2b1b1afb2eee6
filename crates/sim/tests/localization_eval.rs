//! The localization evaluation end to end, short: with rendered frames through the whole vision,
//! PCBL finds the walking robot from an unknown start; with modelled percepts, both filters find
//! it again after it is carried off. Same seed, same run.

use cmpack_field::Field;
use cmpack_localization::{
    Localizer, MotionModel, ObservationModel, ParticleFilter, ParticleParameters, Pcbl, PcblParameters, Start,
};
use cmpack_sim::localization_eval::{LocalizationEvalParameters, PerceptionKind, RunSetup, run_localization_eval};

fn filters(seed: u64) -> Vec<(String, Box<dyn Localizer + Send>)> {
    let field = Field::default();
    let (observations, motion) = (ObservationModel::default(), MotionModel::default());
    vec![
        (
            "pcbl".to_owned(),
            Box::new(Pcbl::new(&field, observations, motion, PcblParameters::default(), Start::Unknown)),
        ),
        (
            "particles".to_owned(),
            Box::new(ParticleFilter::new(
                &field,
                observations,
                motion,
                ParticleParameters::default(),
                Start::Unknown,
                seed,
            )),
        ),
    ]
}

#[test]
fn with_rendered_frames_pcbl_finds_the_walking_robot_from_an_unknown_start() {
    let parameters = LocalizationEvalParameters { kidnap_interval: 100.0, ..LocalizationEvalParameters::default() };
    let setup = RunSetup { seconds: 8.0, seed: 1, perception: PerceptionKind::Rendered };
    let field = Field::default();
    let pcbl = vec![filters(1).remove(0)];
    let record = run_localization_eval(setup, &field, ObservationModel::default(), &parameters, pcbl).unwrap();
    assert_eq!(record.frames.0, 200);
    assert!(record.frames.1 > 100, "{} frames with a landmark", record.frames.1);
    assert!(record.kidnaps.is_empty());
    let scores = &record.filters[0].scores;
    assert!(scores.converge_s.is_some_and(|seconds| seconds <= 5.0), "{scores:?}");
    assert!(scores.position_error_mean_m < 0.12 && scores.heading_error_mean_deg < 6.0, "{scores:?}");
}

#[test]
fn with_modelled_percepts_both_filters_recover_from_a_kidnap_and_a_seed_repeats_its_run() {
    let parameters = LocalizationEvalParameters { kidnap_interval: 12.0, ..LocalizationEvalParameters::default() };
    let setup = RunSetup { seconds: 20.0, seed: 3, perception: PerceptionKind::Modelled };
    let field = Field::default();
    let record = run_localization_eval(setup, &field, ObservationModel::default(), &parameters, filters(3)).unwrap();
    assert_eq!(record.kidnaps, [12.0]);
    let kidnapped_at = record.truth.iter().position(|(time, _)| *time >= 12.0).unwrap();
    let jump = record.truth[kidnapped_at].1.origin().distance(&record.truth[kidnapped_at - 1].1.origin());
    assert!(jump >= parameters.kidnap_min_distance, "carried {jump} m");
    for filter in &record.filters {
        let recovery = filter.scores.kidnap_recovery_s.as_slice();
        assert!(matches!(recovery, [Some(seconds)] if *seconds <= 5.0), "{}: {:?}", filter.name, filter.scores);
    }
    let again = run_localization_eval(setup, &field, ObservationModel::default(), &parameters, filters(3)).unwrap();
    assert_eq!(again.truth, record.truth);
    assert_eq!(again.filters[1].track, record.filters[1].track);
    let short = RunSetup { seconds: 2.0, ..setup };
    let no_filters = Vec::new();
    let modelled = run_localization_eval(short, &field, ObservationModel::default(), &parameters, no_filters).unwrap();
    let rendered_setup = RunSetup { perception: PerceptionKind::Rendered, ..short };
    let rendered =
        run_localization_eval(rendered_setup, &field, ObservationModel::default(), &parameters, Vec::new()).unwrap();
    assert_eq!(rendered.truth, modelled.truth, "the walk does not depend on how it is seen");
    let far = LocalizationEvalParameters { kidnap_min_distance: 100.0, kidnap_interval: 1.0, ..parameters };
    let error = run_localization_eval(short, &field, ObservationModel::default(), &far, Vec::new()).unwrap_err();
    assert!(error.to_string().contains("kidnap_min_distance = 100"), "{error}");
}
