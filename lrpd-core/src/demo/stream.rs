//! Streaming readers for the common layout of demonstration files: rows go
//! straight from a small read buffer into the [`Frame`]s the learner reads,
//! with no copy of the file, no table of parsed strings or optional cells
//! and no intermediate columns.
//!
//! [`read_fast`] accepts only what it can decide exactly like the full
//! readers ([`read_csv`](super::read_csv), [`read_json`](super::read_json))
//! and gives the very same demonstration, bit for bit. On anything else —
//! any error (a bad cell, a long gap, time going back, ...) and any unusual
//! but valid layout (quoted CSV fields, CR line ends, spaces around values,
//! JSON keys in another order, ...) — it returns `Ok(None)`, and the caller
//! reads the file with the full reader, whose result or located error is
//! then the answer. Errors are therefore exactly the full readers' (same
//! messages, rows and columns), and a valid file costs one pass.
//!
//! [`load_streaming`] is [`load`](super::load) on top of it.

use std::io::Read;
use std::path::Path;

use nalgebra::{Point2, Point3};

use super::csv::read_leading_comments;
use super::decimal;
use super::error::DemoError;
use super::frame::{Demonstration, Frame, SCHEMA_VERSION};
use super::gaps::{is_angle_column, wrap_angle, COLUMNS, NUM_COLUMNS};
use super::json::SCHEMA_NAME;
use super::load::{load_bytes, Format, LoadOptions, MAX_FILE_BYTES};

/// Bytes read from the source at a time.
const CHUNK: usize = 1 << 20;

/// The longest line (CSV) or frame object (JSON) the fast path handles.
const MAX_RECORD: usize = 64 << 10;

/// Reads a demonstration in `format` from `reader` in one streaming pass,
/// or `Ok(None)` when the full reader must decide (see the module
/// documentation). `size_hint` (the file's length, if known) sizes the
/// frames once. C3D always gives `Ok(None)`.
///
/// The demonstration's `source` is the file's, possibly empty:
/// [`load`](super::load) and [`load_streaming`] put the path there.
pub fn read_fast<R: Read>(
    reader: R,
    format: Format,
    size_hint: Option<u64>,
    options: &LoadOptions,
) -> std::io::Result<Option<Demonstration>> {
    let mut input = Input::new(reader);
    match format {
        Format::Csv => read_csv_fast(&mut input, size_hint, options),
        Format::Json => read_json_fast(&mut input, size_hint, options),
        Format::C3d => Ok(None),
    }
}

/// [`load`](super::load) through [`read_fast`]: the same checks, results and
/// errors, with the file streamed when it is in the common layout.
pub fn load_streaming(
    path: impl AsRef<Path>,
    options: &LoadOptions,
) -> Result<Demonstration, DemoError> {
    let path = path.as_ref();
    let format = Format::from_path(path)?;
    let io = |e: std::io::Error| DemoError::io(e).with_path(path);
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(io(std::io::Error::other("not a regular file")));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(io(std::io::Error::other(format!(
            "larger than {MAX_FILE_BYTES} bytes"
        ))));
    }
    let file = std::fs::File::open(path).map_err(io)?;
    let mut counted = Counted::new(file.take(MAX_FILE_BYTES + 1));
    if let Ok(Some(mut demo)) = read_fast(&mut counted, format, Some(meta.len()), options) {
        if counted.bytes <= MAX_FILE_BYTES {
            if demo.source.is_empty() {
                demo.source = path.display().to_string();
            }
            return Ok(demo);
        }
    }
    let bytes = std::fs::read(path).map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(io(std::io::Error::other(format!(
            "larger than {MAX_FILE_BYTES} bytes"
        ))));
    }
    load_bytes(path, format, &bytes, options)
}

/// A reader that counts the bytes it delivers.
#[derive(Debug)]
pub struct Counted<R> {
    inner: R,
    /// Bytes read so far.
    pub bytes: u64,
}

impl<R> Counted<R> {
    /// Counts what `inner` delivers.
    pub fn new(inner: R) -> Self {
        Counted { inner, bytes: 0 }
    }
}

impl<R: Read> Read for Counted<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.bytes += n as u64;
        Ok(n)
    }
}

/// A refillable window on the source: a fixed buffer, refilled by moving
/// the unconsumed tail to its front.
struct Input<R> {
    reader: R,
    buf: Box<[u8]>,
    /// Unconsumed bytes are `buf[pos..len]`.
    pos: usize,
    len: usize,
    eof: bool,
    /// Bytes consumed before `buf[0]`.
    offset: u64,
}

impl<R: Read> Input<R> {
    fn new(reader: R) -> Self {
        Input {
            reader,
            buf: vec![0; CHUNK].into_boxed_slice(),
            pos: 0,
            len: 0,
            eof: false,
            offset: 0,
        }
    }

    /// Makes at least `want` (at most `CHUNK / 2`) unconsumed bytes
    /// available unless the source ends first; returns the unconsumed bytes.
    fn fill(&mut self, want: usize) -> std::io::Result<&[u8]> {
        if self.len - self.pos < want && !self.eof {
            self.buf.copy_within(self.pos..self.len, 0);
            self.offset += self.pos as u64;
            self.len -= self.pos;
            self.pos = 0;
            while self.len < self.buf.len() && !self.eof {
                match self.reader.read(&mut self.buf[self.len..]) {
                    Ok(0) => self.eof = true,
                    Ok(n) => self.len += n,
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                    Err(e) => return Err(e),
                }
            }
        }
        Ok(&self.buf[self.pos..self.len])
    }

    /// The next line without its `\n` (`None` at the end; `Some(Err(()))`
    /// for a line longer than [`MAX_RECORD`]).
    fn line(&mut self) -> std::io::Result<Option<Result<&[u8], ()>>> {
        let eof = {
            let rest = self.fill(MAX_RECORD)?;
            if rest.is_empty() {
                return Ok(None);
            }
            self.eof
        };
        let rest = &self.buf[self.pos..self.len];
        let (len, next) = match rest.iter().position(|&b| b == b'\n') {
            Some(i) => (i, i + 1),
            None if eof => (rest.len(), rest.len()),
            None => return Ok(Some(Err(()))),
        };
        let start = self.pos;
        self.pos += next;
        Ok(Some(Ok(&self.buf[start..start + len])))
    }

    /// Bytes consumed so far.
    fn consumed(&self) -> u64 {
        self.offset + self.pos as u64
    }
}

/// Unwraps a fast-path condition: `None` means "the full reader decides".
macro_rules! need {
    ($e:expr) => {
        match $e {
            Some(v) => v,
            None => return Ok(None),
        }
    };
}

/// Frames as they are read: missing cells are NaN (never a valid value:
/// every read value is finite), angles already wrapped; the runs of
/// missing cells are recorded as they end, so that filling them costs
/// nothing for the cells that are there.
struct FrameSink {
    frames: Vec<Frame>,
    /// Whether column `c` has a value.
    present: [bool; NUM_COLUMNS],
    /// The first frame of column `c`'s open run of missing cells.
    open: [Option<usize>; NUM_COLUMNS],
    /// Runs of missing cells: (column, first frame, end frame exclusive).
    runs: Vec<(usize, usize, usize)>,
    previous_t: f64,
}

impl FrameSink {
    fn new() -> Self {
        FrameSink {
            frames: Vec::new(),
            present: [false; NUM_COLUMNS],
            open: [None; NUM_COLUMNS],
            runs: Vec::new(),
            previous_t: f64::NEG_INFINITY,
        }
    }

    /// Reserves room for about `rows` more frames (`rows` is an estimate
    /// from the file size: a little more, so the vector is allocated once).
    fn reserve(&mut self, rows: u64) {
        let rows = usize::try_from(rows.saturating_add(rows / 32).saturating_add(64)).unwrap_or(0);
        self.frames.reserve(rows.min(MAX_FILE_BYTES as usize / 8));
    }

    /// Appends a row (`NaN` = missing); `None` when the full reader must
    /// decide (time missing or not increasing).
    #[inline]
    fn push(&mut self, v: &[f64; NUM_COLUMNS]) -> Option<()> {
        let t = v[0];
        // Also refuses NaN (a missing time).
        if t.partial_cmp(&self.previous_t) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        self.previous_t = t;
        let index = self.frames.len();
        for (c, x) in v.iter().enumerate().skip(1) {
            if x.is_nan() {
                if self.open[c].is_none() {
                    self.open[c] = Some(index);
                }
            } else {
                self.present[c] = true;
                if let Some(start) = self.open[c].take() {
                    self.runs.push((c, start, index));
                }
            }
        }
        self.frames.push(Frame {
            t,
            body: Point2::new(v[1], v[2]),
            body_yaw: wrap_angle(v[3]),
            head_yaw: wrap_angle(v[4]),
            hand: Point3::new(v[5], v[6], v[7]),
            visitor: Point2::new(v[8], v[9]),
            stand: Point2::new(v[10], v[11]),
        });
        Some(())
    }

    /// Appends the frames of `next`, read after this sink's: the same
    /// frames, missing cells and runs as if `next`'s rows had been pushed
    /// here; `None` when time does not increase across the seam. Gives
    /// back `next`'s frame vector, emptied, for reuse.
    fn append(&mut self, next: FrameSink) -> Option<Vec<Frame>> {
        let Some(first) = next.frames.first() else {
            return Some(next.frames);
        };
        if first.t.partial_cmp(&self.previous_t) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        self.previous_t = next.previous_t;
        let offset = self.frames.len();
        // Columns whose run open here goes on into `next`'s first frame.
        let mut carried = [false; NUM_COLUMNS];
        for (c, carry) in carried.iter_mut().enumerate().skip(1) {
            self.present[c] |= next.present[c];
            let Some(start) = self.open[c] else {
                continue;
            };
            *carry = true;
            if next.open[c] == Some(0) {
                continue; // missing all through `next`: still open
            }
            let end = next
                .runs
                .iter()
                .find(|&&(rc, a, _)| rc == c && a == 0)
                .map_or(0, |&(_, _, b)| b);
            self.runs.push((c, start, offset + end));
            self.open[c] = None;
        }
        for &(c, a, b) in &next.runs {
            if !(a == 0 && carried[c]) {
                self.runs.push((c, offset + a, offset + b));
            }
        }
        for (c, (&open, &carry)) in next.open.iter().zip(&carried).enumerate().skip(1) {
            if let Some(a) = open {
                if !(a == 0 && carry) {
                    self.open[c] = Some(offset + a);
                }
            }
        }
        self.frames.extend_from_slice(&next.frames);
        let mut emptied = next.frames;
        emptied.clear();
        Some(emptied)
    }

    /// Fills the gaps as [`validate`](super::gaps::validate) does; `None`
    /// when it would refuse the table.
    fn finish(mut self, source: String, max_gap: usize) -> Option<Demonstration> {
        let n = self.frames.len();
        if n < 2 || !self.present[1..].iter().all(|&p| p) {
            return None;
        }
        for c in 1..NUM_COLUMNS {
            if let Some(start) = self.open[c].take() {
                self.runs.push((c, start, n));
            }
        }
        for &(c, start, end) in &self.runs {
            fill_run(&mut self.frames, c, start, end, max_gap)?;
        }
        Some(Demonstration {
            version: SCHEMA_VERSION,
            source,
            frames: self.frames,
        })
    }
}

/// Value column `c` (1..12, [`COLUMNS`] order) of a frame.
fn cell(f: &mut Frame, c: usize) -> &mut f64 {
    match c {
        1 => &mut f.body.x,
        2 => &mut f.body.y,
        3 => &mut f.body_yaw,
        4 => &mut f.head_yaw,
        5 => &mut f.hand.x,
        6 => &mut f.hand.y,
        7 => &mut f.hand.z,
        8 => &mut f.visitor.x,
        9 => &mut f.visitor.y,
        10 => &mut f.stand.x,
        _ => &mut f.stand.y,
    }
}

/// Fills the run `start..end` of missing cells of column `c` exactly as
/// `gaps::fill_column` does (linear in time between the valid neighbours,
/// yaws along the shortest arc, the nearest valid value at the ends);
/// `None` for a run longer than `max_gap`.
fn fill_run(
    frames: &mut [Frame],
    c: usize,
    start: usize,
    end: usize,
    max_gap: usize,
) -> Option<()> {
    if end - start > max_gap {
        return None;
    }
    let angle = is_angle_column(c);
    let before = start
        .checked_sub(1)
        .map(|p| (frames[p].t, *cell(&mut frames[p], c)));
    let after = match frames.get_mut(end) {
        Some(f) => Some((f.t, *cell(f, c))),
        None => None,
    };
    for f in &mut frames[start..end] {
        let value = match (before, after) {
            (Some((ta, va)), Some((tb, vb))) => {
                let w = (f.t - ta) / (tb - ta);
                if angle {
                    wrap_angle(va + w * wrap_angle(vb - va))
                } else {
                    va + w * (vb - va)
                }
            }
            (Some((_, v)), None) | (None, Some((_, v))) => v,
            (None, None) => return None,
        };
        *cell(f, c) = value;
    }
    Some(())
}

/// A finite number, as `str::parse` reads it (the full CSV reader's rule).
#[inline]
fn number(text: &[u8]) -> Option<f64> {
    let s = std::str::from_utf8(text).ok()?;
    s.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The CSV fast path: `# ...` comment lines, then the header, then one row
/// per line; no quotes, CRs, blank lines or spaces.
fn read_csv_fast<R: Read>(
    input: &mut Input<R>,
    size_hint: Option<u64>,
    options: &LoadOptions,
) -> std::io::Result<Option<Demonstration>> {
    // A UTF-8 byte-order mark is dropped, as by the full reader.
    if input.fill(3)?.starts_with(b"\xEF\xBB\xBF") {
        input.pos += 3;
    }
    // Comment lines may hold anything but a CR; other lines no quote either.
    let plain = |line: &[u8]| {
        let quote_ok = line.first() == Some(&b'#');
        !line.is_empty() && !line.iter().any(|&b| b == b'\r' || (b == b'"' && !quote_ok))
    };
    // Leading comments: handed to the full reader's own parser.
    let mut prefix = String::new();
    let header: Vec<u8> = loop {
        let line = need!(need!(input.line()?).ok());
        need!(plain(line).then_some(()));
        if line.first() == Some(&b'#') {
            prefix.push_str(need!(std::str::from_utf8(line).ok()));
            prefix.push('\n');
        } else {
            break line.to_vec();
        }
    };
    let source = need!(read_leading_comments(&prefix).ok());
    let header = need!(std::str::from_utf8(&header).ok());
    let names: Vec<&str> = header.split(',').collect();
    if names.iter().any(|n| n.trim() != *n) {
        return Ok(None);
    }
    // For each field of a row, the column it feeds (or none).
    let mut column_of: Vec<Option<usize>> = vec![None; names.len()];
    let mut found = [false; NUM_COLUMNS];
    for (slot, name) in column_of.iter_mut().zip(&names) {
        if let Some(c) = COLUMNS.iter().position(|col| col == name) {
            need!((!found[c]).then_some(()));
            found[c] = true;
            *slot = Some(c);
        }
    }
    need!(found.iter().all(|&f| f).then_some(()));
    let mut sink = FrameSink::new();
    need!(read_rows(input, &column_of, &mut sink, size_hint)?);
    Ok(sink.finish(source, options.max_gap))
}

/// The frames of one chunk of whole lines (time increasing within it,
/// missing cells and their runs as [`FrameSink`] keeps them), and the
/// chunk's length in bytes.
type Parsed = Option<(FrameSink, usize)>;

/// The data rows, chunk by chunk: with two or more cores, a worker thread
/// parses chunks into frames while this one reads the next ones, parses
/// those the worker cannot take yet and appends them all in file order.
fn read_rows<R: Read>(
    input: &mut Input<R>,
    column_of: &[Option<usize>],
    sink: &mut FrameSink,
    size_hint: Option<u64>,
) -> std::io::Result<Option<()>> {
    let mut sized = size_hint.is_none();
    // Appends a chunk's frames; gives back its emptied frame vector.
    let mut append = |sink: &mut FrameSink, parsed: Parsed, consumed: u64| {
        let (part, bytes) = parsed?;
        let rows = part.frames.len();
        if !sized && rows > 0 {
            // Size the frames once from the first chunk's mean row length.
            sized = true;
            let per_row = (bytes / rows).max(1) as u64;
            let rest = size_hint.unwrap_or(0).saturating_sub(consumed);
            sink.reserve(rows as u64 + rest / per_row);
        }
        sink.append(part)
    };
    // The chunks' byte and frame vectors are reused, so that their pages
    // are faulted in once rather than once a chunk.
    let mut spare_bytes: Vec<Vec<u8>> = Vec::new();
    let mut spare_frames: Vec<Vec<Frame>> = Vec::new();
    let parallel = std::thread::available_parallelism().map_or(1, |n| n.get()) > 1;
    if !parallel {
        while let Some(chunk) = next_chunk(input, spare_bytes.pop().unwrap_or_default())? {
            let chunk = need!(chunk.ok());
            let parsed = parse_rows(&chunk, column_of, spare_frames.pop().unwrap_or_default());
            spare_bytes.push(chunk);
            spare_frames.push(need!(append(sink, parsed, input.consumed())));
        }
        return Ok(Some(()));
    }
    // A chunk goes to the worker when it is free to take it (one chunk
    // parsing, one waiting), and is parsed here otherwise, so that the two
    // threads share the parsing whatever reading and appending cost; the
    // chunks are appended in file order.
    enum Pending {
        Here(Box<Parsed>),
        Worker,
    }
    std::thread::scope(|scope| {
        use std::sync::mpsc::{Receiver, TryRecvError, TrySendError};
        let (to_worker, chunks) = std::sync::mpsc::sync_channel::<(Vec<u8>, Vec<Frame>)>(1);
        let (to_main, results) = std::sync::mpsc::channel::<(Parsed, Vec<u8>)>();
        scope.spawn(move || {
            for (chunk, frames) in chunks {
                let parsed = parse_rows(&chunk, column_of, frames);
                if to_main.send((parsed, chunk)).is_err() {
                    break;
                }
            }
        });
        let mut pending: std::collections::VecDeque<Pending> = Default::default();
        // The front chunk's frames, once parsed (waiting for the worker's
        // only when `wait`); `None` when there is none yet.
        let take_front = |pending: &mut std::collections::VecDeque<Pending>,
                          results: &Receiver<(Parsed, Vec<u8>)>,
                          spare_bytes: &mut Vec<Vec<u8>>,
                          wait: bool|
         -> Option<Parsed> {
            match pending.front()? {
                Pending::Here(_) => match pending.pop_front() {
                    Some(Pending::Here(parsed)) => Some(*parsed),
                    _ => None,
                },
                Pending::Worker => {
                    let got = if wait {
                        results.recv().map_err(|_| TryRecvError::Disconnected)
                    } else {
                        results.try_recv()
                    };
                    match got {
                        Ok((parsed, bytes)) => {
                            pending.pop_front();
                            spare_bytes.push(bytes);
                            Some(parsed)
                        }
                        Err(TryRecvError::Empty) => None,
                        // The worker is gone: the full reader decides.
                        Err(TryRecvError::Disconnected) => {
                            pending.pop_front();
                            Some(None)
                        }
                    }
                }
            }
        };
        while let Some(chunk) = next_chunk(input, spare_bytes.pop().unwrap_or_default())? {
            let chunk = need!(chunk.ok());
            let frames = spare_frames.pop().unwrap_or_default();
            match to_worker.try_send((chunk, frames)) {
                Ok(()) => pending.push_back(Pending::Worker),
                Err(TrySendError::Full((chunk, frames))) => {
                    let parsed = parse_rows(&chunk, column_of, frames);
                    pending.push_back(Pending::Here(Box::new(parsed)));
                    spare_bytes.push(chunk);
                }
                Err(TrySendError::Disconnected(_)) => return Ok(None),
            }
            // Append what is ready; never more than a few chunks behind.
            loop {
                let wait = pending.len() > 4;
                match take_front(&mut pending, &results, &mut spare_bytes, wait) {
                    Some(parsed) => {
                        spare_frames.push(need!(append(sink, parsed, input.consumed())));
                    }
                    None => break,
                }
            }
        }
        drop(to_worker);
        while let Some(parsed) = take_front(&mut pending, &results, &mut spare_bytes, true) {
            spare_frames.push(need!(append(sink, parsed, input.consumed())));
        }
        Ok(Some(()))
    })
}

/// The next chunk of whole lines, in `buffer` (`Some(Err(()))` for a line
/// too long).
fn next_chunk<R: Read>(
    input: &mut Input<R>,
    mut buffer: Vec<u8>,
) -> std::io::Result<Option<Result<Vec<u8>, ()>>> {
    let eof = {
        let rest = input.fill(CHUNK / 2)?;
        if rest.is_empty() {
            return Ok(None);
        }
        input.eof
    };
    let rest = &input.buf[input.pos..input.len];
    let cut = if eof {
        rest.len()
    } else {
        match rest.iter().rposition(|&b| b == b'\n') {
            Some(i) => i + 1,
            None => return Ok(Some(Err(()))),
        }
    };
    buffer.clear();
    buffer.extend_from_slice(&rest[..cut]);
    input.pos += cut;
    Ok(Some(Ok(buffer)))
}

/// Parses whole data lines into frames (`NaN` = missing cell, as
/// [`FrameSink::push`] takes them), into `frames` (a spare vector, cleared
/// first); `None` when the full reader must
/// decide: time not increasing, a blank line, a quote, a CR, a field count other
/// than the header's, a cell `str::parse` does not read as a finite
/// number (spaces included), a missing time, non-UTF-8 text.
///
/// A row of plain decimals (the writer's layout) is read in one pass by
/// [`plain_row`]; any other line by [`general_row`], whose rule it is.
fn parse_rows(chunk: &[u8], column_of: &[Option<usize>], mut frames: Vec<Frame>) -> Parsed {
    let body = chunk.strip_suffix(b"\n").unwrap_or(chunk);
    frames.clear();
    let mut rows = FrameSink::new();
    rows.frames = frames;
    rows.reserve(chunk.len() as u64 / 128);
    let mut at = 0;
    while at <= body.len() {
        let rest = &body[at..];
        if let Some((values, len)) = plain_row(rest, column_of) {
            rows.push(&values)?;
            at += len + 1;
            continue;
        }
        let len = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len());
        if let Some(values) = general_row(&rest[..len], column_of)? {
            rows.push(&values)?;
        }
        at += len + 1;
    }
    Some((rows, chunk.len()))
}

/// A data line of plain decimals and empty cells at the start of `text`
/// (fields the header does not name: any ASCII but quotes and CRs), with
/// its length up to the `\n` or the end; `None` for anything else, which
/// [`general_row`] then decides. Gives exactly `general_row`'s values.
#[inline]
fn plain_row(text: &[u8], column_of: &[Option<usize>]) -> Option<([f64; NUM_COLUMNS], usize)> {
    if text.first() == Some(&b'#') {
        return None; // a comment line
    }
    let mut values = [f64::NAN; NUM_COLUMNS];
    let mut i = 0;
    for (n, slot) in column_of.iter().enumerate() {
        if n > 0 {
            if text.get(i) != Some(&b',') {
                return None; // fewer fields than the header
            }
            i += 1;
        }
        let field = &text[i..];
        match *slot {
            Some(c) => {
                let (v, len) = decimal::plain(field)?;
                values[c] = v;
                i += len;
            }
            None => {
                let len = field
                    .iter()
                    .position(|&b| b == b',' || b == b'\n' || b == b'"' || b == b'\r' || b >= 0x80)
                    .unwrap_or(field.len());
                i += len;
            }
        }
    }
    if !matches!(text.get(i), None | Some(b'\n')) || values[0].is_nan() {
        return None; // more fields than the header, another byte, or no time
    }
    Some((values, i))
}

/// One data line by the general rule (see [`parse_rows`]): `Some(None)`
/// for a comment line, `None` when the full reader must decide.
fn general_row(line: &[u8], column_of: &[Option<usize>]) -> Option<Option<[f64; NUM_COLUMNS]>> {
    match line.first() {
        None => return None,
        Some(b'#') => {
            // A comment line: skipped, but must be UTF-8 and hold no CR.
            if line.contains(&b'\r') {
                return None;
            }
            std::str::from_utf8(line).ok()?;
            return Some(None);
        }
        Some(_) => {}
    }
    if line.iter().any(|&b| b == b'"' || b == b'\r') {
        return None;
    }
    let text = std::str::from_utf8(line).ok()?;
    let mut values = [f64::NAN; NUM_COLUMNS];
    // Fields end at commas (ASCII, so every cut is a char boundary).
    let bytes = text.as_bytes();
    let mut start = 0;
    let mut end = 0;
    for (n, slot) in column_of.iter().enumerate() {
        if n > 0 {
            if end >= bytes.len() {
                return None; // fewer fields than the header
            }
            start = end + 1;
        }
        end = bytes[start..]
            .iter()
            .position(|&b| b == b',')
            .map_or(bytes.len(), |i| start + i);
        if let Some(c) = *slot {
            let field = text.get(start..end)?;
            if !field.is_empty() {
                values[c] = field.parse::<f64>().ok().filter(|v| v.is_finite())?;
            }
        }
    }
    if end != bytes.len() || values[0].is_nan() {
        return None; // more fields than the header, or no time
    }
    Some(Some(values))
}

/// A JSON tokenizer over the refillable window, for the fast path: whole
/// tokens are looked at only inside a window of at least [`MAX_RECORD`]
/// bytes, refilled at frame boundaries.
struct Json<'a, R> {
    input: &'a mut Input<R>,
}

impl<R: Read> Json<'_, R> {
    fn skip_ws(&mut self) -> std::io::Result<()> {
        loop {
            let rest = self.input.fill(1)?;
            let n = rest
                .iter()
                .take_while(|b| matches!(b, b' ' | b'\n' | b'\t' | b'\r'))
                .count();
            let all = n == rest.len() && !rest.is_empty();
            self.input.pos += n;
            if !all {
                return Ok(());
            }
        }
    }

    /// Consumes `token` (after whitespace) if it is next.
    fn eat(&mut self, token: &[u8]) -> std::io::Result<bool> {
        self.skip_ws()?;
        let rest = self.input.fill(token.len())?;
        if rest.starts_with(token) {
            self.input.pos += token.len();
            return Ok(true);
        }
        Ok(false)
    }

    /// A JSON number (strict grammar) or `null` (NaN); `None` otherwise.
    fn number_or_null(&mut self) -> std::io::Result<Option<f64>> {
        self.skip_ws()?;
        self.input.fill(64)?;
        let eof = self.input.eof;
        let rest = &self.input.buf[self.input.pos..self.input.len];
        if rest.starts_with(b"null") {
            self.input.pos += 4;
            return Ok(Some(f64::NAN));
        }
        let len = json_number_len(rest);
        if len == 0 || len == rest.len() && !eof {
            return Ok(None);
        }
        let v = number(&rest[..len]);
        self.input.pos += len;
        Ok(v)
    }

    /// A string without escapes or control characters (the fast path's
    /// keys and schema name), as raw bytes.
    fn simple_string(&mut self) -> std::io::Result<Option<Vec<u8>>> {
        self.skip_ws()?;
        let rest = self.input.fill(MAX_RECORD)?;
        if rest.first() != Some(&b'"') {
            return Ok(None);
        }
        let Some(end) = rest[1..]
            .iter()
            .position(|&b| b == b'"' || b == b'\\' || b < 0x20)
        else {
            return Ok(None);
        };
        if rest[1 + end] != b'"' {
            return Ok(None);
        }
        let s = rest[1..1 + end].to_vec();
        self.input.pos += end + 2;
        Ok(Some(s))
    }

    /// Any JSON string, decoded by serde_json (escapes included).
    fn string(&mut self) -> std::io::Result<Option<String>> {
        self.skip_ws()?;
        let rest = self.input.fill(MAX_RECORD)?;
        if rest.first() != Some(&b'"') {
            return Ok(None);
        }
        let mut i = 1;
        while i < rest.len() {
            match rest[i] {
                b'\\' => i += 2,
                b'"' => break,
                _ => i += 1,
            }
        }
        if i >= rest.len() {
            return Ok(None);
        }
        let s = serde_json::from_slice::<String>(&rest[..=i]).ok();
        self.input.pos += i + 1;
        Ok(s)
    }
}

/// The length of the JSON number at the start of `s` (0 if none):
/// `-? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?`.
fn json_number_len(s: &[u8]) -> usize {
    let digits = |from: usize| {
        s[from.min(s.len())..]
            .iter()
            .take_while(|b| b.is_ascii_digit())
            .count()
    };
    let mut i = usize::from(s.first() == Some(&b'-'));
    match s.get(i) {
        Some(b'0') => i += 1,
        Some(b'1'..=b'9') => i += digits(i),
        _ => return 0,
    }
    if s.get(i) == Some(&b'.') {
        let d = digits(i + 1);
        if d == 0 {
            return 0;
        }
        i += 1 + d;
    }
    if matches!(s.get(i), Some(b'e' | b'E')) {
        let mut j = i + 1;
        if matches!(s.get(j), Some(b'+' | b'-')) {
            j += 1;
        }
        let d = digits(j);
        if d == 0 {
            return 0;
        }
        i = j + d;
    }
    // A number must end at a delimiter.
    match s.get(i) {
        None | Some(b',' | b']' | b'}' | b' ' | b'\n' | b'\t' | b'\r') => i,
        _ => 0,
    }
}

/// The frame keys, in the order the writer puts them, with their arity
/// (0: a number, n: an array of n numbers) and first column.
const FRAME_KEYS: [(&[u8], usize, usize); 7] = [
    (b"t", 0, 0),
    (b"body", 2, 1),
    (b"body_yaw", 0, 3),
    (b"head_yaw", 0, 4),
    (b"hand", 3, 5),
    (b"visitor", 2, 8),
    (b"stand", 2, 10),
];

/// The JSON fast path: `{"schema":"lrpd-demonstration","version":1,
/// "source":...,"frames":[...]}` in this key order (source optional), each
/// frame with exactly the seven keys in the writer's order, numbers or
/// `null`s.
fn read_json_fast<R: Read>(
    input: &mut Input<R>,
    size_hint: Option<u64>,
    options: &LoadOptions,
) -> std::io::Result<Option<Demonstration>> {
    if input.fill(3)?.starts_with(b"\xEF\xBB\xBF") {
        input.pos += 3;
    }
    let mut json = Json { input };
    need!(json.eat(b"{")?.then_some(()));
    need!((json.simple_string()?.as_deref() == Some(b"schema".as_slice())).then_some(()));
    need!(json.eat(b":")?.then_some(()));
    need!((json.simple_string()?.as_deref() == Some(SCHEMA_NAME.as_bytes())).then_some(()));
    need!(json.eat(b",")?.then_some(()));
    need!((json.simple_string()?.as_deref() == Some(b"version".as_slice())).then_some(()));
    need!(json.eat(b":")?.then_some(()));
    need!(json.eat(b"1")?.then_some(()));
    need!(json.eat(b",")?.then_some(()));
    let mut key = need!(json.simple_string()?);
    let mut source = String::new();
    if key == b"source" {
        need!(json.eat(b":")?.then_some(()));
        source = need!(json.string()?);
        need!(json.eat(b",")?.then_some(()));
        key = need!(json.simple_string()?);
    }
    need!((key == b"frames").then_some(()));
    need!(json.eat(b":")?.then_some(()));
    need!(json.eat(b"[")?.then_some(()));
    let mut sink = FrameSink::new();
    let start = json.input.consumed();
    let mut sized = size_hint.is_none();
    let mut rows = 0u64;
    if !json.eat(b"]")? {
        loop {
            json.input.fill(MAX_RECORD)?;
            need!(json.eat(b"{")?.then_some(()));
            let mut values = [f64::NAN; NUM_COLUMNS];
            for (i, (name, arity, column)) in FRAME_KEYS.iter().enumerate() {
                if i > 0 {
                    need!(json.eat(b",")?.then_some(()));
                }
                need!((json.simple_string()?.as_deref() == Some(*name)).then_some(()));
                need!(json.eat(b":")?.then_some(()));
                if *arity == 0 {
                    values[*column] = need!(json.number_or_null()?);
                } else if !json.eat(b"null")? {
                    need!(json.eat(b"[")?.then_some(()));
                    for k in 0..*arity {
                        if k > 0 {
                            need!(json.eat(b",")?.then_some(()));
                        }
                        values[column + k] = need!(json.number_or_null()?);
                    }
                    need!(json.eat(b"]")?.then_some(()));
                }
            }
            need!(json.eat(b"}")?.then_some(()));
            if values[0].is_nan() {
                return Ok(None);
            }
            need!(sink.push(&values));
            rows += 1;
            if !sized && rows == 256 {
                sized = true;
                let per_row = (json.input.consumed() - start) / rows;
                if let Some(total) = size_hint {
                    let rest = total.saturating_sub(json.input.consumed());
                    sink.reserve(rest / per_row.max(1));
                }
            }
            if json.eat(b"]")? {
                break;
            }
            need!(json.eat(b",")?.then_some(()));
        }
    }
    need!(json.eat(b"}")?.then_some(()));
    json.skip_ws()?;
    need!(json.input.fill(1)?.is_empty().then_some(()));
    Ok(sink.finish(source, options.max_gap))
}
