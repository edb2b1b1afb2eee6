//! Turning motion intents into motion requests: a script (a kick, the trap) is asked for once,
//! until the motion system has played it, rather than every frame (which would play it again and again).

use std::sync::Arc;

use cmpack_behavior::MotionIntent;
use cmpack_motion::{BuiltinScript, MotionRequest, MotionScript, MotionStateKind};

/// The script in progress, if any.
#[derive(Debug, Clone, Default)]
pub struct ScriptLatch {
    playing: Option<(BuiltinScript, bool)>,
    scripts: Vec<(BuiltinScript, Arc<MotionScript>)>,
}

impl ScriptLatch {
    /// The script of `builtin`, parsed once.
    fn script(&mut self, builtin: BuiltinScript) -> Arc<MotionScript> {
        if let Some((_, script)) = self.scripts.iter().find(|(known, _)| *known == builtin) {
            return script.clone();
        }
        let script = Arc::new(MotionScript::builtin(builtin));
        self.scripts.push((builtin, script.clone()));
        script
    }

    /// The request for `intent` while the motion system is in `state`: a script is requested until
    /// the system plays it, then nothing more is asked of it until it has finished.
    pub fn request(&mut self, intent: MotionIntent, state: MotionStateKind) -> MotionRequest {
        if let Some((builtin, seen_playing)) = self.playing {
            let playing = state == MotionStateKind::Playing;
            match (seen_playing, playing) {
                (false, false) => return MotionRequest::Play(self.script(builtin)),
                (_, true) => {
                    self.playing = Some((builtin, true));
                    return MotionRequest::Stand;
                }
                (true, false) => self.playing = None,
            }
        }
        match intent {
            MotionIntent::Stand => MotionRequest::Stand,
            MotionIntent::Walk(velocity) => MotionRequest::Walk(velocity),
            MotionIntent::Play(builtin) => {
                self.playing = Some((builtin, false));
                MotionRequest::Play(self.script(builtin))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cmpack_motion::BodyVelocity;

    #[test]
    fn a_kick_is_asked_for_until_it_plays_and_not_again_until_it_has_finished() {
        let mut latch = ScriptLatch::default();
        let kick = MotionIntent::Play(BuiltinScript::ForwardKick);
        let walk = MotionIntent::Walk(BodyVelocity::new(0.1, 0.0, 0.0));
        assert!(matches!(latch.request(kick, MotionStateKind::Walking), MotionRequest::Play(_)));
        assert!(matches!(latch.request(walk, MotionStateKind::Transition), MotionRequest::Play(_)), "still to start");
        assert_eq!(latch.request(kick, MotionStateKind::Playing), MotionRequest::Stand);
        assert_eq!(latch.request(kick, MotionStateKind::Playing), MotionRequest::Stand);
        assert_eq!(
            latch.request(walk, MotionStateKind::Standing),
            MotionRequest::Walk(BodyVelocity::new(0.1, 0.0, 0.0))
        );
        assert!(matches!(latch.request(kick, MotionStateKind::Standing), MotionRequest::Play(_)), "a new kick");
    }
}
