//! Demonstrations: the recorded frames, their file formats and their validation.

mod c3d;
mod csv;
mod decimal;
mod error;
mod frame;
mod gaps;
mod json;
mod load;
mod marker_map;
mod plausible;
mod stream;
mod synth;

pub use self::c3d::{read_recording, Processor, Recording};
pub use self::csv::{read_csv, save_csv};
pub use error::{DemoError, Location, Row};
pub use frame::{Demonstration, Frame, INTERCEPT_OFFSET, SCHEMA_VERSION};
pub use gaps::{COLUMNS, DEFAULT_MAX_GAP};
pub use json::{read_json, save_json, SCHEMA_NAME};
pub use load::{flat_values, load, load_bytes, Format, LoadOptions, MAX_FILE_BYTES};
pub use marker_map::{read_c3d, MarkerMap, StandMarkers, YawMarkers};
pub use plausible::{check_plausible, check_plausible_with, Plausibility};
pub use stream::{load_streaming, read_fast, Counted};
pub use synth::{empty_c3d, write_c3d};
