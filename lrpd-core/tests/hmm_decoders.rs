//! Viterbi decoders: agreement between the structured, dense and a naive
//! reference decoder (including ties), input validation, known answers.

use lrpd_core::hmm::{
    viterbi, viterbi_dense, viterbi_structured, DenseTransitions, Emissions, HmmError,
    StreamingViterbi, Transitions, ViterbiPath,
};
use proptest::prelude::*;

/// Textbook O(T·K²) Viterbi with stored backpointers; lowest index wins ties.
fn reference(log_pi: &[f64], log_b: &[Vec<f64>], log_a: &[f64]) -> ViterbiPath {
    let k = log_pi.len();
    let mut delta: Vec<f64> = log_pi.iter().zip(&log_b[0]).map(|(p, b)| p + b).collect();
    let mut back: Vec<Vec<usize>> = Vec::new();
    for b in &log_b[1..] {
        let mut next = vec![0.0; k];
        let mut bp = vec![0; k];
        for j in 0..k {
            let mut best = delta[0] + log_a[j];
            let mut arg = 0;
            for (i, d) in delta.iter().enumerate().skip(1) {
                let v = d + log_a[i * k + j];
                if v > best {
                    best = v;
                    arg = i;
                }
            }
            next[j] = best + b[j];
            bp[j] = arg;
        }
        delta = next;
        back.push(bp);
    }
    let mut s = 0;
    for (j, d) in delta.iter().enumerate() {
        if *d > delta[s] {
            s = j;
        }
    }
    let log_prob = delta[s];
    let mut states = vec![s];
    for bp in back.iter().rev() {
        s = bp[s];
        states.push(s);
    }
    states.reverse();
    ViterbiPath { states, log_prob }
}

fn emissions(rows: &[Vec<f64>]) -> Emissions {
    Emissions::from_rows(rows).expect("valid emissions")
}

/// Values drawn from a small set so that ties are frequent; includes -inf.
fn tie_prone() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => (0u8..4).prop_map(|x| -f64::from(x)),
        1 => Just(f64::NEG_INFINITY),
        2 => -5.0f64..0.0,
    ]
}

/// A random problem: (log_pi, T × K log-emissions) with K in `ks`, T in 1..12.
fn problem(ks: std::ops::Range<usize>) -> impl Strategy<Value = (Vec<f64>, Vec<Vec<f64>>)> {
    ks.prop_flat_map(|k| {
        (
            prop::collection::vec(tie_prone(), k),
            prop::collection::vec(prop::collection::vec(tie_prone(), k), 1..12),
        )
    })
}

fn same(a: &ViterbiPath, b: &ViterbiPath) -> bool {
    a.states == b.states && (a.log_prob == b.log_prob || (a.log_prob - b.log_prob).abs() <= 1e-9)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn streaming_matches_structured_for_any_blocks(
        (log_pi, rows) in problem(1..11),
        stay in prop_oneof![Just(0.0), Just(1.0), Just(0.5), 0.0f64..=1.0],
        uniform in any::<bool>(),
        cuts in prop::collection::vec(0usize..12, 0..4),
    ) {
        let k = log_pi.len();
        let transitions = if uniform { Transitions::Uniform } else { Transitions::Sticky { stay } };
        let whole = viterbi_structured(&log_pi, &emissions(&rows), &transitions);
        let mut stream = StreamingViterbi::new(&log_pi, &transitions, rows.len());
        prop_assert!(whole.is_ok() && stream.is_ok());
        let flat: Vec<f64> = rows.concat();
        let mut bounds: Vec<usize> = cuts.iter().map(|c| c.min(&rows.len()) * k).collect();
        bounds.push(0);
        bounds.push(flat.len());
        bounds.sort_unstable();
        if let Ok(stream) = stream.as_mut() {
            for w in bounds.windows(2) {
                prop_assert!(stream.push(&flat[w[0]..w[1]]).is_ok());
            }
        }
        let (w, s) = match (whole, stream.and_then(StreamingViterbi::finish)) {
            (Ok(w), Ok(s)) => (w, s),
            (w, s) => return Err(TestCaseError::fail(format!("{w:?} / {s:?}"))),
        };
        prop_assert_eq!(&w.states, &s.states);
        prop_assert_eq!(w.log_prob.to_bits(), s.log_prob.to_bits());
    }

    #[test]
    fn structured_and_dense_agree_exactly_even_with_ties(
        (log_pi, rows) in problem(1..18),
        stay in prop_oneof![Just(0.0), Just(1.0), Just(0.5), 0.0f64..=1.0],
        uniform in any::<bool>(),
    ) {
        let k = log_pi.len();
        let transitions = if uniform { Transitions::Uniform } else { Transitions::Sticky { stay } };
        let e = emissions(&rows);
        let structured = viterbi_structured(&log_pi, &e, &transitions);
        let dense = transitions
            .to_dense(k)
            .and_then(|d| viterbi_dense(&log_pi, &e, &d));
        prop_assert!(structured.is_ok() && dense.is_ok());
        let (s, d) = (structured.unwrap_or_else(|_| unreachable!()), dense.unwrap_or_else(|_| unreachable!()));
        prop_assert_eq!(&s.states, &d.states);
        prop_assert!(s.log_prob == d.log_prob || (s.log_prob - d.log_prob).abs() <= 1e-9,
            "{} vs {}", s.log_prob, d.log_prob);
        prop_assert_eq!(s.states.len(), rows.len());
    }

    #[test]
    fn dense_matches_the_naive_reference_for_any_k(
        (log_pi, rows) in problem(1..41),
        seed in any::<u64>(),
    ) {
        let k = log_pi.len();
        // Tie-prone transition scores derived from the seed.
        let mut x = seed;
        let log_a: Vec<f64> = (0..k * k)
            .map(|_| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                match x >> 61 {
                    0 => f64::NEG_INFINITY,
                    r => -((r % 3) as f64),
                }
            })
            .collect();
        let a = DenseTransitions::from_log(k, &log_a);
        prop_assert!(a.is_ok());
        let a = a.unwrap_or_else(|_| unreachable!());
        let fast = viterbi_dense(&log_pi, &emissions(&rows), &a);
        prop_assert!(fast.is_ok());
        let fast = fast.unwrap_or_else(|_| unreachable!());
        let slow = reference(&log_pi, &rows, &log_a);
        prop_assert!(same(&fast, &slow), "fast {:?}\nslow {:?}", fast, slow);
    }

    #[test]
    fn dense_matches_the_reference_on_continuous_problems(
        k in 1usize..70,
        t in 1usize..30,
        seed in any::<u64>(),
    ) {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            -((x >> 11) as f64) / (1u64 << 53) as f64 * 10.0
        };
        let log_pi: Vec<f64> = (0..k).map(|_| next()).collect();
        let log_a: Vec<f64> = (0..k * k).map(|_| next()).collect();
        let rows: Vec<Vec<f64>> = (0..t).map(|_| (0..k).map(|_| next()).collect()).collect();
        let a = DenseTransitions::from_log(k, &log_a).unwrap_or_else(|e| panic!("{e}"));
        let fast = viterbi_dense(&log_pi, &emissions(&rows), &a).unwrap_or_else(|e| panic!("{e}"));
        let slow = reference(&log_pi, &rows, &log_a);
        prop_assert_eq!(fast, slow);
    }
}

#[test]
fn ties_go_to_the_lowest_state_index() {
    // Everything equal: the path is all zeros in both decoders.
    let rows = vec![vec![-1.0; 4]; 5];
    let log_pi = vec![-(4f64).ln(); 4];
    let s = viterbi_structured(&log_pi, &emissions(&rows), &Transitions::Uniform).expect("decodes");
    assert_eq!(s.states, vec![0; 5]);
    let d = viterbi_dense(
        &log_pi,
        &emissions(&rows),
        &Transitions::Uniform.to_dense(4).expect("dense"),
    )
    .expect("decodes");
    assert_eq!(d, s);
    // A tie between states 2 and 3 at the end resolves to 2.
    let rows = vec![vec![-9.0, -9.0, -1.0, -1.0]];
    let s = viterbi(&log_pi, &emissions(&rows), &Transitions::Uniform).expect("decodes");
    assert_eq!(s.states, vec![2]);
}

#[test]
fn a_known_two_state_answer() {
    // Classic example: stay probability 0.9; observations favour 0,0,1,1,1.
    let ln = f64::ln;
    let rows = vec![
        vec![ln(0.9), ln(0.1)],
        vec![ln(0.8), ln(0.2)],
        vec![ln(0.3), ln(0.7)],
        vec![ln(0.2), ln(0.8)],
        vec![ln(0.1), ln(0.9)],
    ];
    let log_pi = vec![ln(0.5), ln(0.5)];
    let p = viterbi(
        &log_pi,
        &emissions(&rows),
        &Transitions::Sticky { stay: 0.9 },
    )
    .expect("decodes");
    assert_eq!(p.states, vec![0, 0, 1, 1, 1]);
    let expected = ln(0.5)
        + ln(0.9)
        + ln(0.9)
        + ln(0.8)
        + ln(0.1)
        + ln(0.7)
        + ln(0.9)
        + ln(0.8)
        + ln(0.9)
        + ln(0.9);
    assert!((p.log_prob - expected).abs() < 1e-12);
    // Uniform transitions: each step is independent, so the path follows
    // the emissions and the log-probability includes ln(1/2) per step.
    let u = viterbi(&log_pi, &emissions(&rows), &Transitions::Uniform).expect("decodes");
    assert_eq!(u.states, vec![0, 0, 1, 1, 1]);
    let expected = ln(0.5) + 4.0 * ln(0.5) + ln(0.9) + ln(0.8) + ln(0.7) + ln(0.8) + ln(0.9);
    assert!((u.log_prob - expected).abs() < 1e-12);
}

#[test]
fn a_single_state_model_always_stays() {
    let rows = vec![vec![-1.0]; 3];
    for stay in [0.0, 0.3, 1.0] {
        let p = viterbi_structured(&[0.0], &emissions(&rows), &Transitions::Sticky { stay })
            .expect("decodes");
        assert_eq!(p.states, vec![0, 0, 0]);
        assert_eq!(p.log_prob, -3.0);
    }
}

#[test]
fn impossible_observations_give_minus_infinity() {
    let rows = vec![vec![-1.0, -1.0], vec![f64::NEG_INFINITY, f64::NEG_INFINITY]];
    let p = viterbi(&[0.0, 0.0], &emissions(&rows), &Transitions::Uniform).expect("decodes");
    assert_eq!(p.log_prob, f64::NEG_INFINITY);
    assert_eq!(p.states, vec![0, 0]);
}

#[test]
fn invalid_inputs_are_errors() {
    assert_eq!(
        Emissions::new(2, 2, vec![0.0; 3]),
        Err(HmmError::DimensionMismatch {
            what: "emissions",
            expected: 4,
            found: 3,
        })
    );
    assert_eq!(Emissions::new(1, 0, vec![]), Err(HmmError::NoStates));
    assert!(matches!(
        Emissions::new(1, 2, vec![0.0, f64::NAN]),
        Err(HmmError::InvalidLogProb { index: 1, .. })
    ));
    assert!(matches!(
        Emissions::new(1, 2, vec![f64::INFINITY, 0.0]),
        Err(HmmError::InvalidLogProb { index: 0, .. })
    ));
    assert!(matches!(
        Emissions::from_rows(&[vec![0.0, 0.0], vec![0.0]]),
        Err(HmmError::DimensionMismatch { .. })
    ));
    let e = emissions(&[vec![0.0, 0.0]]);
    assert_eq!(
        viterbi(&[0.0], &e, &Transitions::Uniform),
        Err(HmmError::DimensionMismatch {
            what: "log_pi",
            expected: 2,
            found: 1
        })
    );
    assert!(matches!(
        viterbi(&[0.0, f64::NAN], &e, &Transitions::Uniform),
        Err(HmmError::InvalidLogProb { what: "log_pi", .. })
    ));
    let empty = Emissions::new(0, 2, vec![]).expect("shape ok");
    assert_eq!(
        viterbi(&[0.0, 0.0], &empty, &Transitions::Uniform),
        Err(HmmError::NoObservations)
    );
    assert_eq!(
        viterbi(&[0.0, 0.0], &e, &Transitions::Sticky { stay: 1.5 }),
        Err(HmmError::InvalidStay(1.5))
    );
    assert!(matches!(
        viterbi(&[0.0, 0.0], &e, &Transitions::Sticky { stay: f64::NAN }),
        Err(HmmError::InvalidStay(_))
    ));
    let dense = DenseTransitions::from_probs(2, &[0.5, 0.5, 0.5, 0.5]).expect("valid");
    assert_eq!(
        viterbi_structured(&[0.0, 0.0], &e, &Transitions::Dense(dense.clone())),
        Err(HmmError::NotStructured)
    );
    let three = DenseTransitions::from_probs(1, &[1.0]).expect("valid");
    assert!(matches!(
        viterbi_dense(&[0.0, 0.0], &e, &three),
        Err(HmmError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        DenseTransitions::from_probs(2, &[0.5, 0.6, 0.5, 0.5]),
        Err(HmmError::NotNormalised { row: 0, .. })
    ));
    assert!(matches!(
        DenseTransitions::from_probs(2, &[1.5, -0.5, 0.5, 0.5]),
        Err(HmmError::InvalidProb { index: 1, .. })
    ));
    assert!(matches!(
        DenseTransitions::from_log(2, &[0.0, 0.0, 0.0]),
        Err(HmmError::DimensionMismatch { .. })
    ));
    assert_eq!(
        HmmError::NotNormalised { row: 0, sum: 1.1 }.to_string(),
        "transition matrix row 0 sums to 1.1, expected 1 (tolerance 1e-6)"
    );
}

#[test]
fn dense_transition_accessors() {
    let d = DenseTransitions::from_probs(2, &[0.25, 0.75, 1.0, 0.0]).expect("valid");
    assert_eq!(d.k(), 2);
    assert_eq!(d.log_prob(0, 1), Some(0.75f64.ln()));
    assert_eq!(d.log_prob(1, 1), Some(f64::NEG_INFINITY));
    assert_eq!(d.log_prob(2, 0), None);
    assert_eq!(d.log_matrix_transposed()[1], 0.0);
    let s = Transitions::Sticky { stay: 0.7 }
        .to_dense(3)
        .expect("dense");
    assert_eq!(s.log_prob(1, 1), Some(0.7f64.ln()));
    assert_eq!(s.log_prob(1, 2), Some(((1.0f64 - 0.7) / 2.0).ln()));
}
