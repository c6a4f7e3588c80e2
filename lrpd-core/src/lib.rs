//! LRPD: learning reactive Playful programs from one demonstration.
//!
//! ```text
//! demonstration ─▶ calibrate (the head's share, the arm's side) ─▶ features
//!               ─▶ inverse (φ_i) ─▶ activation (HMM/Viterbi per resource)
//!               ─▶ evaluate (intervals of d) ─▶ factor (flat tree, branches) ─▶ script
//! ```
//!
//! The public API: [`learn`] and [`learn_pooled`] with their
//! [`LearnOptions`] (the [`Evaluator`] among them: the segmentation, the
//! paper's intervals or any [`Classifier`]) and [`Learned`] result; the modules [`demo`]
//! (demonstrations and their file formats), [`report`] (the learning
//! report), [`vocabulary`] (Pepper's resources, primitives and targets) and
//! [`hmm`] (the Viterbi decoders); and, re-exported below, the types the
//! options and the result are made of, and the per-frame features and
//! inverse-model residuals for diagnostics. The stages themselves
//! (calibration, features, inverse models, activation, evaluation,
//! factorization) are private modules.

pub mod demo;
pub mod hmm;
pub mod report;
pub mod vocabulary;

mod activation;
mod calibrate;
mod evaluate;
mod factor;
mod features;
mod inverse;
mod learn;
mod parallel;

pub use activation::{ActivationError, ResourceActivations, Switching, DEFAULT_STAY};
pub use evaluate::{
    Classifier, Domain, IntervalClassifier, Samples, SegmentParams, TreeClassifier,
};
pub use factor::{FlatEntry, Group};
pub use features::{compute as frame_features, FrameFeatures};
pub use inverse::{residual_sq, Association, InverseParams};
pub use learn::{learn, learn_pooled, Evaluator, LearnError, LearnOptions, Learned, Rejected};
pub use report::Report;
