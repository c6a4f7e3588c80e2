//! The Pepper vocabulary: the one typed copy of the resource, motor
//! primitive and target names of the Pepper library
//! (`playful/libraries/pepper.pfl`, [`playful::Library::pepper`]).
//!
//! The inverse models (`inverse`), the learner and the simulator's
//! controllers (`stand-sim`) match on these enums instead of spelling names
//! as strings; [`Resource::name`], [`Primitive::from_name`], ... are the only
//! name tables. The library stays the source of truth: a unit test checks
//! that every resource, motor primitive (with its resource and whether it is
//! targeted) and target of [`playful::Library::pepper`] has exactly one
//! variant here, and every variant one declaration there, in the same order.
//! Aliases are the library's job: only canonical names are known here, so
//! resolve a name through the library first.
//!
//! Adding a primitive touches the library, its variant and row here, its
//! inverse model and its controller.

/// Defines a unit enum whose variants each have a canonical name, with
/// `ALL`, `name`, `from_name` and `index`. The names are also the serde names.
macro_rules! vocabulary {
    (
        $(#[$meta:meta])*
        pub enum $enum:ident {
            $($(#[$vmeta:meta])* $variant:ident => $name:literal,)+
        }
    ) => {
        $(#[$meta])*
        #[derive(
            Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord,
            serde::Serialize, serde::Deserialize,
        )]
        pub enum $enum {
            $($(#[$vmeta])* #[serde(rename = $name)] $variant,)+
        }

        impl $enum {
            /// Every variant, in the library's declaration order.
            pub const ALL: [$enum; [$($enum::$variant),+].len()] = [$($enum::$variant),+];

            /// The canonical name, as the library declares it.
            pub const fn name(self) -> &'static str {
                match self {
                    $($enum::$variant => $name,)+
                }
            }

            /// The variant with this canonical name (`None` for any other
            /// name, aliases included).
            pub fn from_name(name: &str) -> Option<$enum> {
                Self::ALL.into_iter().find(|v| v.name() == name)
            }

            /// Its position in [`Self::ALL`].
            pub const fn index(self) -> usize {
                self as usize
            }
        }
    };
}

vocabulary! {
    /// A resource: a part of the robot driven by at most one motor
    /// primitive at a time.
    pub enum Resource {
        /// The base's angular velocity.
        WheelsRotation => "wheels_rotation",
        /// The base's linear velocity (holonomic: independent of rotation).
        WheelsTranslation => "wheels_translation",
        /// The head's yaw.
        Head => "head",
        /// The left arm.
        Arm => "arm",
    }
}

vocabulary! {
    /// A motor primitive: drives one [`Resource`], toward a [`Target`] when
    /// it is targeted.
    pub enum Primitive {
        /// Rotates the body to face the target.
        TurnToward => "turn_toward",
        /// Angular velocity set to 0.
        TurnStop => "turn_stop",
        /// Moves toward the target, keeping a safety distance.
        GoToward => "go_toward",
        /// Linear velocity set to 0.
        GoStop => "go_stop",
        /// Keeps the target in the centre of the field of view.
        LookAt => "look_at",
        /// Points the left arm toward the target.
        PointToward => "point_toward",
        /// Waves the left arm.
        Waving => "waving",
        /// Stops moving the left arm.
        ArmFreeze => "arm_freeze",
    }
}

vocabulary! {
    /// A tracked target a targeted primitive aims at. Its [`Target::index`]
    /// is the index of the per-target quantities of
    /// [`crate::features::FrameFeatures`] and of an association's target.
    pub enum Target {
        /// The visitor: the human detected by the cameras.
        Visitor => "visitor",
        /// The stand, tracked by odometry.
        Stand => "stand",
        /// A virtual fixed point in front of the stand, tracked by odometry.
        Intercept => "intercept",
    }
}

impl Primitive {
    /// The resource it drives.
    pub const fn resource(self) -> Resource {
        match self {
            Primitive::TurnToward | Primitive::TurnStop => Resource::WheelsRotation,
            Primitive::GoToward | Primitive::GoStop => Resource::WheelsTranslation,
            Primitive::LookAt => Resource::Head,
            Primitive::PointToward | Primitive::Waving | Primitive::ArmFreeze => Resource::Arm,
        }
    }

    /// Whether it takes a target.
    pub const fn targeted(self) -> bool {
        matches!(
            self,
            Primitive::TurnToward
                | Primitive::GoToward
                | Primitive::LookAt
                | Primitive::PointToward
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use playful::Library;

    /// Every name of the library has exactly one variant and every variant
    /// one declaration, in the same order; each primitive drives the
    /// library's resource and is targeted as the library says.
    #[test]
    fn matches_the_pepper_library() {
        let lib = Library::pepper();
        let resources: Vec<&str> = lib.resources.iter().map(|r| r.name.as_str()).collect();
        let targets: Vec<&str> = lib.targets.iter().map(|t| t.name.as_str()).collect();
        let motors: Vec<(&str, &str, bool)> = lib
            .motors
            .iter()
            .map(|m| {
                (
                    m.name.as_str(),
                    lib.resources[m.resource].name.as_str(),
                    m.targeted,
                )
            })
            .collect();
        assert!(!resources.is_empty() && !motors.is_empty() && !targets.is_empty());
        assert_eq!(resources, Resource::ALL.map(Resource::name));
        assert_eq!(targets, Target::ALL.map(Target::name));
        let primitives = Primitive::ALL.map(|p| (p.name(), p.resource().name(), p.targeted()));
        assert_eq!(motors, primitives);
    }

    #[test]
    fn names_round_trip() {
        for r in Resource::ALL {
            assert_eq!(Resource::from_name(r.name()), Some(r));
            assert_eq!(Resource::ALL[r.index()], r);
        }
        for p in Primitive::ALL {
            assert_eq!(Primitive::from_name(p.name()), Some(p));
            assert_eq!(Primitive::ALL[p.index()], p);
        }
        for t in Target::ALL {
            assert_eq!(Target::from_name(t.name()), Some(t));
            assert_eq!(Target::ALL[t.index()], t);
        }
        // Aliases are the library's: resolve them there.
        assert_eq!(Primitive::from_name("looking_at"), None);
        assert_eq!(Target::from_name("Stand"), None);
        assert_eq!(
            serde_json::to_string(&Primitive::GoToward).ok().as_deref(),
            Some("\"go_toward\"")
        );
    }
}
