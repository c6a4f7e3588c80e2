//! Every learned script passes the checker, without falling back to the flat
//! tree, and checking the built script gives exactly the program compiling
//! its printed text gives: property test over random demonstrations (random smooth motions of the demonstrator's body, head and
//! hand, and a random visitor path), learned against the Pepper library.

use lrpd_core::demo::{Demonstration, Frame, SCHEMA_VERSION};
use nalgebra::{Point2, Point3};
use proptest::prelude::*;

/// A random but smooth demonstration: each channel is a sum of a few sines.
fn demonstration(seed: &[f64], frames: usize) -> Demonstration {
    let w = |i: usize, t: f64| {
        let a = seed[i % seed.len()];
        let b = seed[(i + 3) % seed.len()];
        a * (t * (0.2 + b.abs())).sin() + b * (t * 0.07 * (1.0 + a.abs())).cos()
    };
    let frames = (0..frames)
        .map(|k| {
            let t = k as f64 * 0.01;
            Frame {
                t,
                body: Point2::new(3.0 + w(0, t), 1.5 + 0.5 * w(1, t)),
                body_yaw: 2.0 * w(2, t),
                head_yaw: 2.0 * w(3, t),
                hand: Point3::new(3.0 + w(4, t), 1.5 + w(5, t), 1.0 + 0.3 * w(6, t)),
                visitor: Point2::new(2.5 + 2.5 * w(7, t), 1.5 + w(8, t)),
                stand: Point2::new(4.7, 2.7),
            }
        })
        .collect();
    Demonstration {
        version: SCHEMA_VERSION,
        source: "random".into(),
        frames,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn learned_scripts_check(seed in proptest::collection::vec(-1.5f64..1.5, 9), frames in 200usize..1500) {
        let demo = demonstration(&seed, frames);
        let lib = playful::Library::pepper();
        let learned = lrpd_core::learn(&demo, &lib, &Default::default());
        let learned = match learned {
            Ok(l) => l,
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        // Grouping never fell back to the flat tree, and the printed text
        // prints to itself.
        prop_assert!(!learned.report.grouping_fell_back, "{}", learned.text);
        let reparsed = playful::parse(&learned.text).map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
        prop_assert_eq!(playful::print(&reparsed), learned.text.clone());
        // The checked script is the parsed text, spans included, and so is
        // its program: checking the built script gives what compiling the
        // text would.
        prop_assert_eq!(format!("{reparsed:?}"), format!("{:?}", learned.script));
        let compiled = playful::compile_str("<learned>", &learned.text, &lib)
            .map_err(TestCaseError::fail)?;
        prop_assert_eq!(&compiled, &learned.program);
        prop_assert_eq!(format!("{compiled:?}"), format!("{:?}", learned.program));
    }
}
