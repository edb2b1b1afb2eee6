//! A player whose step panics ends the match's step with that panic, whichever thread stepped it,
//! instead of hanging the match or losing the message.

use std::panic::{AssertUnwindSafe, catch_unwind};

use cmpack_behavior::{Behaviour, Chaser, ChaserParameters, Decision, Role, Situation};
use cmpack_sim::referee::TeamSide;
use cmpack_sim::simulated_match::{MatchSetup, SimulatedMatch};

/// Plays as a chaser until `at` seconds, then panics.
struct PanicsAt {
    chaser: Chaser,
    at: f64,
}

impl Behaviour for PanicsAt {
    fn decide(&mut self, situation: &Situation) -> Decision {
        assert!(situation.time < self.at, "the scripted player gives up at {} s", self.at);
        self.chaser.decide(situation)
    }

    fn role(&self) -> &'static str {
        "panics"
    }

    fn team_role(&self) -> Role {
        Role::PrimaryAttacker
    }
}

#[test]
fn a_players_panic_comes_out_of_the_matchs_step_on_any_number_of_threads() {
    for threads in [1, 2, 3] {
        // Four robots; the last listed gives up half a second in.
        let players = vec![(TeamSide::Home, 1), (TeamSide::Home, 2), (TeamSide::Away, 1), (TeamSide::Away, 2)];
        let setup = MatchSetup::with_players(players, 5);
        let mut game = SimulatedMatch::with_behaviours(setup, |side, player| {
            let at = if (side, player) == (TeamSide::Away, 2) { 0.5 } else { f64::INFINITY };
            Box::new(PanicsAt { chaser: Chaser::new(ChaserParameters::default()), at })
        })
        .expect("a valid match");
        game.set_threads(threads).expect("threads start");
        let panic = catch_unwind(AssertUnwindSafe(|| {
            while game.time() < 5.0 {
                game.step().expect("no error before the panic");
            }
        }))
        .expect_err("the scripted player panics");
        let message = panic
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| panic.downcast_ref::<&str>().copied())
            .expect("a panic with a message");
        assert!(message.contains("gives up at 0.5 s"), "{threads} threads: {message}");
        assert!(game.time() < 1.0, "{threads} threads: stepped to {} s", game.time());
        // Dropping the match ends its workers (the test would hang otherwise).
        drop(game);
    }
}
