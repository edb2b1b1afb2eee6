//! The page: the HTML template with the style, the scripts, the document, the tracks, the
//! supporters' sampled fields, the radial models and any recorded camera put in,
//! so that one file holds everything (no server, no network, nothing beside it).

use cmpack_field::Field;
use cmpack_sim::render::shipped_color_classes;
use cmpack_sim::replay::{Replay, ReplaySummary};

use crate::ViewError;
use crate::base64::base64;
use crate::camera_frames::encode_camera_frames;
use crate::meta::PageMeta;
use crate::pack::{compressed, pack_tracks};
use crate::radial_points::encode_radial_points;
use crate::support_fields::SupportFields;
use crate::tracks::{ROBOT_CHANNELS, encode_tracks};

const TEMPLATE: &str = include_str!("../page/viewer.html");
const STYLE: &str = include_str!("../page/viewer.css");
/// The scripts, in the order they run (each file one part of the viewer).
const SCRIPTS: [&str; 8] = [
    include_str!("../page/data.js"),
    include_str!("../page/field.js"),
    include_str!("../page/scene.js"),
    include_str!("../page/layers.js"),
    include_str!("../page/camera.js"),
    include_str!("../page/timeline.js"),
    include_str!("../page/panel.js"),
    include_str!("../page/player.js"),
];

/// The self-contained HTML page that plays `replay` on `field`.
pub fn page_html(replay: &Replay, field: &Field) -> Result<String, ViewError> {
    if replay.record.frames.is_empty() {
        return Err(ViewError::NoFrames);
    }
    let players = &replay.header.players;
    let fields = SupportFields::of(replay, field)?;
    let tracks = encode_tracks(&replay.record.frames, players, &fields.grid_of)?;
    let radial = encode_radial_points(&replay.record.frames, players.len())?;
    let classes =
        || shipped_color_classes().map_err(|error| ViewError::Template(format!("the shipped colour classes: {error}")));
    let camera = encode_camera_frames(replay, classes)?;
    let (camera_meta, camera_bytes) = camera.map_or((None, Vec::new()), |(meta, bytes)| (Some(meta), bytes));
    let meta = PageMeta::new(replay, field, &tracks.roles, fields.layout, camera_meta)?;
    // `<` written as an escape, so that no text in the document can end its script element.
    let meta = serde_json::to_string(&meta)?.replace('<', "\\u003c");
    let header = &replay.header;
    let [home, away] = ReplaySummary::of(replay).score;
    let title = escaped(&format!("cmpack: {} {home} - {away} {} (seed {})", header.home, header.away, header.seed));
    let script = SCRIPTS.join("\n");
    let series = 2 + replay.header.players.len() * ROBOT_CHANNELS;
    let tracks = base64(&pack_tracks(&tracks.bytes, replay.record.frames.len(), series)?);
    let fields = base64(&compressed(&fields.levels)?);
    let radial = base64(&compressed(&radial)?);
    let camera = base64(&compressed(&camera_bytes)?);
    filled(
        TEMPLATE,
        &[
            ("title", &title),
            ("style", STYLE),
            ("script", &script),
            ("meta", &meta),
            ("tracks", &tracks),
            ("fields", &fields),
            ("radial", &radial),
            ("camera", &camera),
        ],
    )
}

/// `text` with `&`, `<`, `>` and `"` as HTML character references.
fn escaped(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// `template` with each `{{name}}` replaced by its value, in one pass (so that no value is
/// searched for names); a name without a value is an error.
fn filled(template: &str, values: &[(&str, &str)]) -> Result<String, ViewError> {
    let mut page = String::with_capacity(template.len() + values.iter().map(|(_, value)| value.len()).sum::<usize>());
    let mut rest = template;
    while let Some(start) = rest.find("{{") {
        page.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let end = after.find("}}").ok_or_else(|| ViewError::Template("an unclosed {{".to_owned()))?;
        let name = &after[..end];
        let value = values.iter().find(|(known, _)| *known == name).map(|(_, value)| *value);
        page.push_str(value.ok_or_else(|| ViewError::Template(format!("no value for {{{{{name}}}}}")))?);
        rest = &after[end + 2..];
    }
    page.push_str(rest);
    Ok(page)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_template_is_filled_in_one_pass() {
        let page = filled("<{{a}}|{{b}}>", &[("a", "{{b}}"), ("b", "2")]).unwrap();
        assert_eq!(page, "<{{b}}|2>");
        assert!(matches!(filled("{{c}}", &[]), Err(ViewError::Template(_))));
        assert_eq!(escaped(r#"a<b>&"c""#), "a&lt;b&gt;&amp;&quot;c&quot;");
    }

    #[test]
    fn a_replay_without_frames_has_no_page() {
        use cmpack_sim::replay::ReplayHeader;
        use cmpack_sim::simulated_match::MatchRecord;
        let header = ReplayHeader::current("cmpack", "chasers", 1, "modelled", 10.0, Vec::new());
        let replay = Replay { header, record: MatchRecord::default(), players: Vec::new() };
        assert!(matches!(page_html(&replay, &Field::default()), Err(ViewError::NoFrames)));
    }
}
