//! Marker maps from JSON: fuzz-ish properties (no panic on mutated maps,
//! every error names the map and the reason, valid maps round-trip).

use lrpd_core::demo::{MarkerMap, StandMarkers, YawMarkers};
use proptest::prelude::*;

const VALID: &str = r#"{"body": ["LASI", "RASI"], "body_yaw": {"left": "LASI", "right": "RASI"},
"head_yaw": {"back": "HeadTop", "front": "HeadFront"}, "hand": "LFIN",
"visitor": ["Visitor:LFHD"], "stand": {"fixed": [0, 3000]}}"#;

fn name() -> impl Strategy<Value = String> {
    "[A-Za-z][A-Za-z0-9_:]{0,8}"
}

fn yaw() -> impl Strategy<Value = YawMarkers> {
    prop_oneof![
        (name(), name()).prop_map(|(front, back)| YawMarkers::FrontBack { front, back }),
        (name(), name()).prop_map(|(left, right)| YawMarkers::LeftRight { left, right }),
    ]
}

fn map() -> impl Strategy<Value = MarkerMap> {
    (
        prop::collection::vec(name(), 1..4),
        yaw(),
        yaw(),
        name(),
        prop::collection::vec(name(), 1..3),
        prop_oneof![
            prop::collection::vec(name(), 1..3).prop_map(StandMarkers::Markers),
            (-1e4f64..1e4, -1e4f64..1e4).prop_map(|(x, y)| StandMarkers::Fixed([x, y])),
        ],
    )
        .prop_map(
            |(body, body_yaw, head_yaw, hand, visitor, stand)| MarkerMap {
                body,
                body_yaw,
                head_yaw,
                hand,
                visitor,
                stand,
            },
        )
}

#[test]
fn the_documented_example_reads() {
    let m = MarkerMap::from_json(VALID).expect("valid");
    assert_eq!(m.stand, StandMarkers::Fixed([0.0, 3000.0]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn valid_maps_round_trip(m in map()) {
        let text = serde_json::to_string(&m).expect("serializes");
        prop_assert_eq!(MarkerMap::from_json(&text).ok(), Some(m));
    }

    #[test]
    fn mutated_maps_never_panic(cut in 0usize..400, at in 0usize..400, byte in 0u8..128) {
        let mut text = VALID.as_bytes().to_vec();
        let at = at % text.len();
        text[at] = byte;
        text.truncate(cut.max(1).min(text.len()));
        let text = String::from_utf8_lossy(&text);
        if let Err(e) = MarkerMap::from_json(&text) {
            let message = e.to_string();
            prop_assert!(message.contains("invalid marker map: "), "{}", message);
        }
    }
}
