//! Workspace root: examples and end-to-end tests.
