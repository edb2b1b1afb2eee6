//! The supporters' potential fields as the page shades them: for every plan a frame records
//! (a supporter's role and what its field was made of), the field sampled from the live code over
//! the carpet in cells of [`FIELD_CELL`] metres, home frame, each cell a level from 1 (the
//! lowest value) to 255 (the upper [`TOP_QUANTILE`] and above), spaced as squares so that the
//! shape of the minima shows beside the steep walls; 0 marks a cell off the carpet. A plan lasts
//! several frames: each is sampled once.

use cmpack_behavior::potential_fields::{PotentialGrid, PotentialParameters, SupporterPotential, SupporterRole};
use cmpack_field::Field;
use cmpack_sim::referee::TeamSide;
use cmpack_sim::replay::Replay;
use cmpack_sim::simulated_match::{SupportRecord, point_to_home};
use rayon::prelude::*;
use serde::Serialize;

use crate::ViewError;

/// The side of a cell of the sampled fields, metres.
pub const FIELD_CELL: f64 = 0.1;
/// The levels reach up to this quantile of a field's values; higher values share the top level.
pub const TOP_QUANTILE: f64 = 0.95;
/// A frame's robot that follows no plan has this grid number.
pub const NO_FIELD: u16 = u16::MAX;

/// Where the grids' cells are, for the page: row by row from the lowest y, each row from the
/// lowest x, home frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FieldGridLayout {
    /// The centre of the first cell: x, y, metres.
    pub first_centre: (f64, f64),
    /// The cells' side, metres.
    pub spacing: f64,
    /// Cells in a row.
    pub columns: usize,
    /// Rows.
    pub rows: usize,
    /// How many grids there are.
    pub count: usize,
}

/// Every plan's field, sampled, and which one each robot follows in each frame.
#[derive(Debug, Clone, PartialEq)]
pub struct SupportFields {
    /// Where the cells are.
    pub layout: FieldGridLayout,
    /// The grids' levels, `columns x rows` a grid, one grid after another.
    pub levels: Vec<u8>,
    /// Per frame, per robot in the header's order: the grid of the plan it follows, or [`NO_FIELD`].
    pub grid_of: Vec<u16>,
}

/// A recorded plan's field, sampled in the home frame (`field`), for a robot of `side`, which
/// sees the field as `own_field`.
fn sampled(
    field: &Field,
    own_field: &Field,
    parameters: &PotentialParameters,
    side: TeamSide,
    plan: &SupportRecord,
) -> Result<PotentialGrid, ViewError> {
    let role = SupporterRole::from_name(&plan.role)
        .ok_or_else(|| ViewError::Replay(format!("a supporter plan of the unknown role {:?}", plan.role)))?;
    let scene = plan.scene_of(side).placed_on(own_field);
    let potential = SupporterPotential { role, parameters, scene: &scene };
    // The half turn between the frames is its own inverse: a home point in the team's frame.
    Ok(PotentialGrid::sample(field, FIELD_CELL, |point| potential.at(point_to_home(side, point))))
}

/// The levels of `values` (NaN off the carpet).
fn levels(values: &[f64]) -> Vec<u8> {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|value| value.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let Some(&least) = sorted.first() else { return vec![0; values.len()] };
    let top = sorted[((sorted.len() - 1) as f64 * TOP_QUANTILE) as usize];
    let span = (top - least).max(1e-12);
    values
        .iter()
        .map(|&value| {
            if value.is_finite() {
                1 + (254.0 * ((value - least) / span).clamp(0.0, 1.0).sqrt()).round() as u8
            } else {
                0
            }
        })
        .collect()
}

impl SupportFields {
    /// The fields of every plan in `replay`, played on `field`.
    pub fn of(replay: &Replay, field: &Field) -> Result<Self, ViewError> {
        let players = &replay.header.players;
        // The distinct plans in order: a robot's plan is new when it differs from its last frame's.
        let mut plans: Vec<(usize, &SupportRecord)> = Vec::new();
        let mut last: Vec<Option<(&SupportRecord, u16)>> = vec![None; players.len()];
        let mut grid_of = Vec::with_capacity(replay.record.frames.len() * players.len());
        for frame in &replay.record.frames {
            for (index, robot) in frame.robots.iter().enumerate().take(players.len()) {
                let grid = match (&robot.support, last[index]) {
                    (None, _) => NO_FIELD,
                    (Some(plan), Some((previous, grid))) if plan == previous => grid,
                    (Some(plan), _) => {
                        let grid =
                            u16::try_from(plans.len()).ok().filter(|&grid| grid != NO_FIELD).ok_or_else(|| {
                                ViewError::Replay(format!("more than {} supporter plans to draw", NO_FIELD))
                            })?;
                        plans.push((index, plan));
                        grid
                    }
                };
                last[index] = robot.support.as_ref().map(|plan| (plan, grid));
                grid_of.push(grid);
            }
        }
        let parameters = replay.header.potential_fields;
        // Each team's field as the team sees it, by `TeamSide::index`.
        let own_fields = [field.clone(), field.seen_from_other_end()];
        let grids: Vec<PotentialGrid> = plans
            .par_iter()
            .map(|&(index, plan)| {
                let side = players[index].team;
                sampled(field, &own_fields[side.index()], &parameters, side, plan)
            })
            .collect::<Result<_, _>>()?;
        let template = PotentialGrid::sample(field, FIELD_CELL, |_| 0.0);
        let (columns, cells) = (template.columns, template.values.len());
        let mut levels_of_all = Vec::with_capacity(grids.len() * cells);
        for grid in &grids {
            levels_of_all.extend(levels(&grid.values));
        }
        let layout = FieldGridLayout {
            first_centre: template.first_centre,
            spacing: FIELD_CELL,
            columns,
            rows: cells / columns,
            count: grids.len(),
        };
        Ok(Self { layout, levels: levels_of_all, grid_of })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_rise_as_squares_up_to_the_quantile_and_mark_the_cells_off_the_carpet() {
        let mut values: Vec<f64> = (0..=100).map(f64::from).collect();
        values.push(f64::NAN);
        values.push(1e9);
        let levels = levels(&values);
        assert_eq!(levels[0], 1, "the lowest");
        assert_eq!(levels[25], 1 + (254.0 * (25.0_f64 / 95.0).sqrt()).round() as u8);
        assert_eq!(levels[100], 255, "above the quantile");
        assert_eq!(levels[101], 0, "off the carpet");
        assert_eq!(levels[102], 255);
        assert!(levels[..=95].windows(2).all(|pair| pair[0] < pair[1]), "rising");
    }
}
