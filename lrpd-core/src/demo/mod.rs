//! Demonstrations: the recorded frames, their file formats and their validation.

mod frame;

pub use frame::{Demonstration, Frame, INTERCEPT_OFFSET, SCHEMA_VERSION};
