//! One module per subcommand; each has an `Args` (clap) and a `run`.

pub mod btcpp;
pub mod check;
pub mod convert;
pub mod demonstrate;
pub mod dot;
pub mod learn;
pub mod main_job;
pub mod markers;
pub mod plot;
pub mod replay;
pub mod rust;
pub mod score;
pub mod simulate;
pub mod trace;
