//! The team network: each message a robot sends (a team packet's bytes) reaches each of its
//! teammates (never the other team) after a latency with some jitter, unless it is lost on the way.

use std::path::Path;

use cmpack_config::{InvalidField, TomlFileError, checks, read_validated_toml_file};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use crate::referee::TeamSide;

/// How the network behaves (seconds, fractions).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NetworkParameters {
    /// The mean time a message takes, seconds.
    pub latency: f64,
    /// A message takes the latency give or take up to this much (uniformly), seconds.
    pub jitter: f64,
    /// The fraction of deliveries lost.
    pub loss: f64,
}

impl Default for NetworkParameters {
    fn default() -> Self {
        Self { latency: 0.1, jitter: 0.05, loss: 0.1 }
    }
}

impl NetworkParameters {
    /// Reads a TOML file over the defaults and checks it; a bad value is reported at its line.
    pub fn from_toml_file(path: &Path) -> Result<Self, TomlFileError> {
        read_validated_toml_file(path, Self::validate)
    }

    /// Times zero or more (the jitter no larger than the latency), the loss a fraction.
    pub fn validate(&self) -> Result<(), InvalidField> {
        checks::non_negative("latency", self.latency)?;
        checks::non_negative("jitter", self.jitter)?;
        if self.jitter > self.latency {
            return Err(InvalidField::new("jitter", format!("{} must not exceed the latency", self.jitter)));
        }
        checks::fraction("loss", self.loss)
    }
}

/// A message on its way.
#[derive(Debug, Clone, PartialEq)]
struct InFlight {
    arrives: f64,
    sent: u64,
    side: TeamSide,
    receiver: u8,
    message: Vec<u8>,
}

/// Messages in flight between teammates.
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    parameters: NetworkParameters,
    in_flight: Vec<InFlight>,
    sent: u64,
}

impl Network {
    /// An idle network.
    pub fn new(parameters: NetworkParameters) -> Self {
        Self { parameters, in_flight: Vec::new(), sent: 0 }
    }

    /// Sends `message` from player `sender` of `side` at `now` to each of `teammates` (player
    /// numbers; the sender is skipped), each delivery with its own delay and chance of loss.
    pub fn send<R: Rng + ?Sized>(
        &mut self,
        now: f64,
        side: TeamSide,
        sender: u8,
        teammates: &[u8],
        message: &[u8],
        rng: &mut R,
    ) {
        for &receiver in teammates.iter().filter(|&&player| player != sender) {
            self.sent += 1;
            let lost = rng.random_bool(self.parameters.loss);
            let jitter = self.parameters.jitter * rng.random_range(-1.0..=1.0);
            if !lost {
                let arrives = now + self.parameters.latency + jitter;
                self.in_flight.push(InFlight { arrives, sent: self.sent, side, receiver, message: message.to_vec() });
            }
        }
    }

    /// The messages that have arrived by `now`, in the order they arrived: `(team, receiver, message)`.
    pub fn deliver(&mut self, now: f64) -> Vec<(TeamSide, u8, Vec<u8>)> {
        let (mut arrived, waiting): (Vec<InFlight>, Vec<InFlight>) =
            self.in_flight.drain(..).partition(|message| message.arrives <= now);
        self.in_flight = waiting;
        arrived.sort_by(|a, b| a.arrives.total_cmp(&b.arrives).then(a.sent.cmp(&b.sent)));
        arrived.into_iter().map(|message| (message.side, message.receiver, message.message)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_pcg::Pcg64Mcg;

    #[test]
    fn messages_reach_teammates_only_after_the_latency_and_a_tenth_are_lost() {
        let mut network = Network::new(NetworkParameters::default());
        let mut rng = Pcg64Mcg::seed_from_u64(3);
        let mut delivered = 0;
        for round in 0..1000 {
            let now = f64::from(round);
            network.send(now, TeamSide::Away, 2, &[1, 2, 3, 4], b"CM", &mut rng);
            assert!(network.deliver(now + 0.049).is_empty(), "nothing comes before latency - jitter");
            let arrived = network.deliver(now + 0.151);
            assert!(
                arrived
                    .iter()
                    .all(|(side, receiver, bytes)| *side == TeamSide::Away && *receiver != 2 && bytes == b"CM")
            );
            delivered += arrived.len();
        }
        let share = delivered as f64 / 3000.0;
        assert!((share - 0.9).abs() < 0.02, "{share}");
        assert!(NetworkParameters { jitter: 0.2, ..NetworkParameters::default() }.validate().is_err());
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/sim/network.toml");
        assert_eq!(NetworkParameters::from_toml_file(&path).unwrap(), NetworkParameters::default());
    }
}
