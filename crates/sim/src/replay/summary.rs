//! What a replay holds, in a few numbers: how long the match lasted, the score, how many frames,
//! messages and referee calls of each kind it recorded.

use serde::Serialize;

use crate::referee::EventKind;
use crate::replay::Replay;

/// A replay in numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplaySummary {
    /// Match time of the last frame, seconds.
    pub duration_s: f64,
    /// Recorded frames.
    pub frames: usize,
    /// Team messages sent.
    pub messages: usize,
    /// Goals: home, away.
    pub score: [u32; 2],
    /// The referee's calls by kind, in the order each kind first came.
    pub events: Vec<(&'static str, usize)>,
}

impl ReplaySummary {
    /// The numbers of `replay`.
    pub fn of(replay: &Replay) -> Self {
        let record = &replay.record;
        let mut score = [0; 2];
        let mut events: Vec<(&'static str, usize)> = Vec::new();
        for event in &record.events {
            if let (EventKind::Goal, Some(team)) = (event.kind, event.team) {
                score[team.index()] += 1;
            }
            match events.iter_mut().find(|(name, _)| *name == event.kind.name()) {
                Some((_, count)) => *count += 1,
                None => events.push((event.kind.name(), 1)),
            }
        }
        Self {
            duration_s: record.frames.last().map_or(0.0, |frame| frame.t),
            frames: record.frames.len(),
            messages: record.messages.len(),
            score,
            events,
        }
    }
}
