//! Demonstrations: the recorded frames, their file formats and their validation.

mod c3d;
mod csv;
mod error;
mod frame;
mod gaps;
mod json;
mod load;
mod marker_map;
mod plausible;
mod stream;
mod synth;

pub use self::c3d::{read_recording, unit_scale, Processor, Recording};
pub use self::csv::{read_csv, save_csv, VERSION_TAG};
pub use error::{DemoError, Location, Row};
pub use frame::{Demonstration, Frame, INTERCEPT_OFFSET, SCHEMA_VERSION};
pub use gaps::{
    is_angle_column, validate, wrap_angle, RawRow, RawTable, COLUMNS, DEFAULT_MAX_GAP, NUM_COLUMNS,
};
pub use json::{read_json, save_json, SCHEMA_NAME};
pub use load::{
    check_writable, flat_values, load, load_bytes, Format, LoadOptions, MAX_FILE_BYTES,
};
pub use marker_map::{edit_distance, find_marker, read_c3d, MarkerMap, StandMarkers, YawMarkers};
pub use plausible::{check_plausible, check_plausible_with, Plausibility};
pub use stream::{load_streaming, read_fast, Counted};
pub use synth::{empty_c3d, write_c3d};
