//! The paper's two demonstrators' strategies as simulator policies: the
//! ground-truth scripts `examples/scripts/demonstrator1.pf` (demonstrator 1,
//! "goes in front of the stand while actively pointing towards it": the
//! paper's Listing 2) and `examples/scripts/demonstrator2.pf` (demonstrator 2,
//! "goes toward the visitor before backing toward the stand": Listing 3,
//! read as pointing at the stand), compiled with `playful!`. Where the
//! listings leave a resource free between two intervals, the scripts meet in
//! the middle of the gap (see the scripts' comments).

playful_macro::playful! {
    /// Demonstrator 1's strategy, compiled.
    pub mod demonstrator1;
    library = pepper;
    file = "../examples/scripts/demonstrator1.pf";
}

playful_macro::playful! {
    /// Demonstrator 2's strategy, compiled.
    pub mod demonstrator2;
    library = pepper;
    file = "../examples/scripts/demonstrator2.pf";
}

crate::compiled_policy!(pub Demonstrator1, demonstrator1);
crate::compiled_policy!(pub Demonstrator2, demonstrator2);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::Pose;
    use crate::control::{Arm, Rotation, Target, Translation};
    use crate::sim::{Observation, Policy};
    use nalgebra::Point2;

    fn at(d: f64) -> Observation {
        Observation {
            t: 0.0,
            visitor: Point2::new(0.0, 1.5),
            stand: Point2::new(4.7, 2.7),
            intercept: Point2::new(4.0, 2.0),
            agent: Pose::new(4.7, 2.2, 0.0),
            head_yaw: 0.0,
            d,
        }
    }

    #[test]
    fn the_strategies_follow_their_scripts() {
        let mut one = Demonstrator1::new();
        let far = one.decide(&at(5.0));
        assert_eq!(
            far.translation,
            Some(Translation::GoToward(Target::Intercept))
        );
        assert_eq!(far.arm, Some(Arm::ArmFreeze));
        assert_eq!(far.rotation, Some(Rotation::TurnToward(Target::Visitor)));
        let near = one.decide(&at(1.0));
        assert_eq!(near.arm, Some(Arm::PointToward(Target::Stand)));
        assert_eq!(near.translation, Some(Translation::GoToward(Target::Stand)));
        let mut two = Demonstrator2::new();
        assert_eq!(two.decide(&at(5.0)).translation, Some(Translation::GoStop));
        assert_eq!(
            two.decide(&at(4.0)).translation,
            Some(Translation::GoToward(Target::Visitor))
        );
        assert_eq!(
            two.decide(&at(1.0)).rotation,
            Some(Rotation::TurnToward(Target::Visitor))
        );
    }
}
