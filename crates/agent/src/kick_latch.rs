//! Turning motion intents into motion requests: a kick is asked for once, until the motion system
//! has played it, rather than every frame (which would play it again and again).

use std::sync::Arc;

use cmpack_motion::{BuiltinScript, MotionRequest, MotionScript, MotionStateKind};

use crate::MotionIntent;

/// The kick in progress, if any.
#[derive(Debug, Clone, Default)]
pub struct KickLatch {
    kicking: Option<(BuiltinScript, bool)>,
    scripts: Vec<(BuiltinScript, Arc<MotionScript>)>,
}

impl KickLatch {
    /// The script of `kick`, parsed once.
    fn script(&mut self, kick: BuiltinScript) -> Arc<MotionScript> {
        if let Some((_, script)) = self.scripts.iter().find(|(known, _)| *known == kick) {
            return script.clone();
        }
        let script = Arc::new(MotionScript::builtin(kick));
        self.scripts.push((kick, script.clone()));
        script
    }

    /// The request for `intent` while the motion system is in `state`: a kick is requested until
    /// the system plays it, then nothing more is asked of it until it has finished.
    pub fn request(&mut self, intent: MotionIntent, state: MotionStateKind) -> MotionRequest {
        if let Some((kick, seen_playing)) = self.kicking {
            let playing = state == MotionStateKind::Playing;
            match (seen_playing, playing) {
                (false, false) => return MotionRequest::Play(self.script(kick)),
                (_, true) => {
                    self.kicking = Some((kick, true));
                    return MotionRequest::Stand;
                }
                (true, false) => self.kicking = None,
            }
        }
        match intent {
            MotionIntent::Stand => MotionRequest::Stand,
            MotionIntent::Walk(velocity) => MotionRequest::Walk(velocity),
            MotionIntent::Kick(kick) => {
                self.kicking = Some((kick, false));
                MotionRequest::Play(self.script(kick))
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
        let mut latch = KickLatch::default();
        let kick = MotionIntent::Kick(BuiltinScript::ForwardKick);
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
