//! LRPD: learning reactive Playful programs from one demonstration.

pub mod demo;
