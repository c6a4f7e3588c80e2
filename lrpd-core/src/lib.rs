//! LRPD: learning reactive Playful programs from one demonstration.
//!
//! ```text
//! demonstration ─▶ features ─▶ inverse (φ_i) ─▶ activation (HMM/Viterbi per resource)
//!               ─▶ evaluate (intervals of d) ─▶ factor (flat tree, branches) ─▶ script
//! ```

pub mod activation;
pub mod demo;
pub mod evaluate;
pub mod factor;
pub mod features;
pub mod hmm;
pub mod inverse;
pub mod learn;
pub mod report;
pub mod vocabulary;

pub use learn::{
    learn, learn_pooled, learn_with, Evaluator, LearnError, LearnOptions, Learned, Rejected,
};
