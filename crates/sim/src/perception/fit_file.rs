//! The fitted observation model as a file: the values, and the bins they came from as comments,
//! as `config/localization/observations.toml` ships it.

use std::fmt::Write;

use cmpack_localization::LandmarkNoise;

use crate::perception::{FIT_BIN_WIDTH, KindFit};

/// How many views the shipped model was fitted to.
pub const OBSERVATION_FIT_FRAMES: u32 = 4000;
/// The seed of the shipped model's views.
pub const OBSERVATION_FIT_SEED: u64 = 0;

/// The model file: the values, with the bins they were fitted to as comments.
pub fn fitted_model_file(frames: u32, seed: u64, fits: &[KindFit; 2]) -> String {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "# The observation model of localization (cmpack-localization, ObservationModel), fitted by\n\
         # `cmpack fit observations --frames {frames} --seed {seed}` to what the whole vision reports on\n\
         # rendered views. Deviations at distance d are fixed + per_metre d + per_square_metre d^2 + inverse / d:\n\
         # metres for ranges, radians for bearings; detection_rate is the share of landmarks fully in view\n\
         # that the vision reports. A kind given in a file is given whole: range, bearing and detection_rate."
    );
    for (name, fit) in [("marker", &fits[0]), ("goal_edge", &fits[1])] {
        let LandmarkNoise { range, bearing, detection_rate } = fit.noise;
        let _ = writeln!(text, "\n[{name}]\ndetection_rate = {detection_rate}");
        for (key, deviation) in [("range", range), ("bearing", bearing)] {
            let _ = writeln!(
                text,
                "{key} = {{ fixed = {}, per_metre = {}, per_square_metre = {}, inverse = {} }}",
                deviation.fixed, deviation.per_metre, deviation.per_square_metre, deviation.inverse
            );
        }
        let _ = writeln!(
            text,
            "# median range error (bias) {:.4} m; robust spreads per {FIT_BIN_WIDTH} m bin:",
            fit.range_bias
        );
        let _ = writeln!(text, "#   distance  reports  range (m)  fitted  bearing (deg)  fitted");
        for bin in &fit.bins {
            let _ = writeln!(
                text,
                "#   {:>8.3}  {:>7}  {:>9.4}  {:>6.4}  {:>13.3}  {:>6.3}",
                bin.distance,
                bin.reports,
                bin.range_deviation,
                range.at(bin.distance),
                bin.bearing_deviation.to_degrees(),
                bearing.at(bin.distance).to_degrees()
            );
        }
    }
    text
}
