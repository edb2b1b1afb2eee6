//! The fitted noise as files: the values, and the bins they came from as comments, as
//! `config/localization/observations.toml` (the landmarks) and `config/sim/perception.toml` (the
//! ball and the robots) ship them.

use std::fmt::Write;

use crate::perception::{FIT_BIN_WIDTH, FIT_MIN_DETECTION_RATE, KindFit, ObjectFit};

/// How many views the shipped observation model was fitted to.
pub const OBSERVATION_FIT_FRAMES: u32 = 4000;
/// The seed of the shipped observation model's views.
pub const OBSERVATION_FIT_SEED: u64 = 0;
/// How many views the shipped perception noise was fitted to (enough for sightings out to 3.5 m).
pub const PERCEPTION_FIT_FRAMES: u32 = 12_000;
/// The seed of the shipped perception noise's views.
pub const PERCEPTION_FIT_SEED: u64 = 0;

/// Writes one kind's deviations, then its bias and the bins they were fitted to as comments.
fn write_deviations(text: &mut String, fit: &KindFit) {
    let (range, bearing) = (fit.noise.range, fit.noise.bearing);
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

/// The observation model's file (markers, then goal edges): the values, with the bins they were
/// fitted to as comments.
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
        let _ = writeln!(text, "\n[{name}]\ndetection_rate = {}", fit.noise.detection_rate);
        write_deviations(&mut text, fit);
    }
    text
}

/// The perception noise's file (the ball, then the robots): the values, with the bins they were
/// fitted to as comments.
pub fn fitted_perception_file(frames: u32, seed: u64, fits: &[ObjectFit; 2]) -> String {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "# The noise of the ball and the robots in modelled perception (cmpack-sim, PerceptionNoise), fitted by\n\
         # `cmpack fit perception --frames {frames} --seed {seed}` to what the whole vision reports on the\n\
         # random game views `cmpack eval vision` scores. A ball is in view when its centre is, a robot when\n\
         # the middle of its uniform band is (inside the image, no robot's body in the way); max_range ends the\n\
         # last distance bin, counting out, where the vision reports at least {FIT_MIN_DETECTION_RATE} of those in view\n\
         # (or where the views' sightings run out), and detection_rate is the share it reports within that\n\
         # range. Deviations at distance d are fixed + per_metre d + per_square_metre d^2 + inverse / d: metres\n\
         # for ranges, radians for bearings. A kind given in a file is given whole. The landmarks' noise is\n\
         # config/localization/observations.toml."
    );
    for (name, fit) in [("ball", &fits[0]), ("robot", &fits[1])] {
        let _ = writeln!(
            text,
            "\n[{name}]\ndetection_rate = {}\nmax_range = {}",
            fit.noise.detection_rate, fit.noise.max_range
        );
        write_deviations(&mut text, &fit.within_range);
        let _ = writeln!(text, "# reported of those in view, per bin (wider where they are sparse):");
        let _ = writeln!(text, "#   from (m)  to (m)  in view  reported");
        for bin in &fit.detection_bins {
            let _ = writeln!(
                text,
                "#   {:>8.3}  {:>6.3}  {:>7}  {:>8.3}",
                bin.low, bin.high, bin.sightings, bin.detection_rate
            );
        }
    }
    text
}
