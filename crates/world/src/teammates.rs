//! Teammates (the CMPack'02 report, section 3.2): where each says it is, trusted as told; what the
//! camera sees of them is not used.

use cmpack_geometry::Isometry2;
use cmpack_geometry::frames::{Field, Robot};

/// A teammate's latest report of itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeammateReport {
    /// Its player number.
    pub player: u8,
    /// Where it says it is.
    pub robot_to_field: Isometry2<Robot, Field>,
    /// When the report arrived, seconds.
    pub received_at: f64,
}

/// The latest report of every teammate heard from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Teammates {
    reports: Vec<TeammateReport>,
}

impl Teammates {
    /// Takes in a report, replacing that player's earlier one.
    pub fn heard(&mut self, report: TeammateReport) {
        match self.reports.iter_mut().find(|known| known.player == report.player) {
            Some(known) => *known = report,
            None => {
                self.reports.push(report);
                self.reports.sort_by_key(|known| known.player);
            }
        }
    }

    /// Every teammate's latest report, by player number.
    pub fn reports(&self) -> &[TeammateReport] {
        &self.reports
    }

    /// Forgets a teammate (taken off the field).
    pub fn forget(&mut self, player: u8) {
        self.reports.retain(|known| known.player != player);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_teammate_is_where_its_latest_report_says() {
        let mut teammates = Teammates::default();
        teammates.heard(TeammateReport { player: 3, robot_to_field: Isometry2::new(1.0, 0.0, 0.0), received_at: 0.5 });
        teammates.heard(TeammateReport { player: 2, robot_to_field: Isometry2::new(0.0, 1.0, 0.0), received_at: 0.6 });
        teammates.heard(TeammateReport { player: 3, robot_to_field: Isometry2::new(1.5, 0.0, 1.0), received_at: 1.0 });
        assert_eq!(teammates.reports().iter().map(|report| report.player).collect::<Vec<_>>(), [2, 3]);
        assert_eq!(teammates.reports()[1].robot_to_field, Isometry2::new(1.5, 0.0, 1.0));
        teammates.forget(2);
        assert_eq!(teammates.reports().len(), 1);
    }
}
