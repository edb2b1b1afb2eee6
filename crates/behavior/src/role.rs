//! The four roles of the CMPack'02 team (report, section 4): the goalie, who never plays another
//! position, and the three field roles the others bid for, in the order they are assigned.

/// What a robot is doing for the team.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// Guards the goal; the only robot allowed to clear the ball from the defence zone.
    Goalie,
    /// Approaches the ball and moves it upfield; assigned first.
    PrimaryAttacker,
    /// Stays downfield of the primary attacker, to recover the ball if the other team takes it; assigned second.
    DefensiveSupporter,
    /// Moves upfield of the primary attacker, to recover the ball if its shot misses; assigned last.
    OffensiveSupporter,
}

impl Role {
    /// Every role: the goalie, then the field roles in the order they are assigned.
    pub const ALL: [Role; 4] =
        [Role::Goalie, Role::PrimaryAttacker, Role::DefensiveSupporter, Role::OffensiveSupporter];

    /// The role's name, as the record and the viewer show it.
    pub fn name(self) -> &'static str {
        match self {
            Role::Goalie => "goalie",
            Role::PrimaryAttacker => "primary attacker",
            Role::DefensiveSupporter => "defensive supporter",
            Role::OffensiveSupporter => "offensive supporter",
        }
    }
}
