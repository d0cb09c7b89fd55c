//! What `cdts eval` and `cdts dynamics` share: a request read with a size limit, a response
//! written as it is computed, and the checks that keep every number in it finite.
//!
//! A batch is evaluated twice: once to find the first sample that cannot be answered (nothing
//! is written then, and the error names the sample and the quantity), once to write each result
//! as it is computed. Memory stays flat in the batch size; the kinematics cost twice, which is
//! small beside the JSON formatting of the same results.

use serde::de::DeserializeOwned;
use serde::Serialize;
use std::fmt;
use std::io::{BufReader, BufWriter, Read, Write};

/// The largest request read from standard input, in bytes (512 MiB, about 1.9 million two-arm
/// configurations): a larger one is refused once this much has been read.
pub const REQUEST_LIMIT: u64 = 512 << 20;

/// The validity range of lengths ([`cdts_core::robot::LENGTH_LIMIT`], where the reason is given):
/// base translations and prismatic joint values must not exceed it in magnitude.
pub const LENGTH_LIMIT: f64 = cdts_core::robot::LENGTH_LIMIT;

/// Whether a length (metres) lies in the validity range; NaN does not.
pub fn length_in_range(x: f64) -> bool {
    x.abs() <= LENGTH_LIMIT
}

/// The first prismatic joint of `q` outside the validity range, as a message; `q` holds one or
/// more arms of `model` one after another. The rule and the words are the kinematics' own
/// ([`cdts_core::kinematics::KinematicsError::OutOfRange`]), which every surface applies.
pub fn prismatic_out_of_range(model: &cdts_core::robot::ArmModel, q: &[f64]) -> Option<String> {
    let n = model.dof().max(1);
    let k = (0..q.len())
        .find(|&k| model.joints[k % n].kind == cdts_core::robot::JointKind::Prismatic && !length_in_range(q[k]))?;
    Some(cdts_core::kinematics::KinematicsError::OutOfRange { joint: k, value: q[k] }.to_string())
}

/// [`prismatic_out_of_range`] for arms of different models, `q` their stacked joints (the index
/// counts from the first arm's first joint).
pub fn prismatic_out_of_range_of_arms(models: &[cdts_core::robot::ArmModel], q: &[f64]) -> Option<String> {
    let kinds = models.iter().flat_map(|m| m.joints.iter().map(|j| j.kind));
    let k =
        kinds.zip(q).position(|(kind, x)| kind == cdts_core::robot::JointKind::Prismatic && !length_in_range(*x))?;
    Some(cdts_core::kinematics::KinematicsError::OutOfRange { joint: k, value: q[k] }.to_string())
}

/// Why a batch could not be read or written.
#[derive(Debug, Clone, PartialEq)]
pub enum BatchError {
    /// Not JSON, or larger than [`REQUEST_LIMIT`].
    Json(String),
    /// JSON, but not of the expected shape (a field of the wrong type, a missing field).
    Shape(String),
    /// The response could not be written (a full disk, a closed pipe).
    Output(String),
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BatchError::Json(e) | BatchError::Shape(e) => write!(f, "invalid request JSON: {e}"),
            BatchError::Output(e) => write!(f, "cannot write the response: {e}"),
        }
    }
}

/// Counts the bytes a reader has given.
struct Counting<R> {
    inner: R,
    count: u64,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count += n as u64;
        Ok(n)
    }
}

/// Parses one JSON document from `reader`, reading at most `limit` bytes: a longer input is
/// refused as soon as the limit is passed, whatever it holds (`/dev/zero` is refused at its
/// first byte, an endless array at the limit).
pub fn read_json<T: DeserializeOwned>(reader: impl Read, limit: u64) -> Result<T, BatchError> {
    read(reader, limit, false)
}

/// [`read_json`] of a document that must be a JSON object `{...}`, as every request and result
/// file is: an array (`[]`, or a request's fields by position) is refused as such.
pub fn read_object<T: DeserializeOwned>(reader: impl Read, limit: u64) -> Result<T, BatchError> {
    read(reader, limit, true)
}

fn read<T: DeserializeOwned>(reader: impl Read, limit: u64, object: bool) -> Result<T, BatchError> {
    let mut counting = Counting { inner: BufReader::with_capacity(1 << 16, reader.take(limit + 1)), count: 0 };
    if object {
        let (skipped, next) = skip_white_space(&mut counting.inner).map_err(|e| BatchError::Json(e.to_string()))?;
        counting.count += skipped;
        expect_object(next)?;
    }
    let parsed = serde_json::from_reader(&mut counting);
    if counting.count > limit {
        return Err(BatchError::Json(format!("the request is larger than the limit of {limit} bytes")));
    }
    parsed.map_err(|e| match e.is_data() {
        true => BatchError::Shape(e.to_string()),
        false => BatchError::Json(e.to_string()),
    })
}

/// Consumes white space; returns how much, and the next byte, left unread (None at the end).
pub fn skip_white_space(reader: &mut impl std::io::BufRead) -> std::io::Result<(u64, Option<u8>)> {
    let mut skipped = 0;
    loop {
        let buf = reader.fill_buf()?;
        if buf.is_empty() {
            return Ok((skipped, None));
        }
        let (consumed, next) = match buf.iter().position(|b| !b.is_ascii_whitespace()) {
            Some(k) => (k, Some(buf[k])),
            None => (buf.len(), None),
        };
        reader.consume(consumed);
        skipped += consumed as u64;
        if next.is_some() {
            return Ok((skipped, next));
        }
    }
}

/// `Ok` when a document starting with `first` may be a JSON object (an empty input is left to
/// the parser, which says so).
pub fn expect_object(first: Option<u8>) -> Result<(), BatchError> {
    match first {
        Some(b'{') | None => Ok(()),
        Some(_) => Err(BatchError::Json("expected a JSON object {...}".into())),
    }
}

/// Writes `{header fields..., "results": [r0, r1, ...]}` one result at a time.
pub struct ResultsWriter<W: Write> {
    out: BufWriter<W>,
    first: bool,
}

fn io(e: impl fmt::Display) -> BatchError {
    BatchError::Output(e.to_string())
}

impl<W: Write> ResultsWriter<W> {
    /// Writes every field of `response` but its `results` (given empty), and opens the results
    /// array: the streamed document has the fields the in-memory response has.
    pub fn begin(out: W, response: &impl Serialize) -> Result<Self, BatchError> {
        let mut out = BufWriter::with_capacity(1 << 16, out);
        let mut header = match serde_json::to_value(response).map_err(io)? {
            serde_json::Value::Object(fields) => fields,
            other => return Err(BatchError::Output(format!("a response must be a JSON object, not {other}"))),
        };
        header.remove("results");
        let text = serde_json::to_string(&header).map_err(io)?;
        // `{...}` without its closing brace, then the results field.
        let open = &text[..text.len() - 1];
        let separator = if header.is_empty() { "" } else { "," };
        write!(out, "{open}{separator}\"results\":[").map_err(io)?;
        Ok(ResultsWriter { out, first: true })
    }

    /// Appends one result.
    pub fn push(&mut self, result: &impl Serialize) -> Result<(), BatchError> {
        if !self.first {
            self.out.write_all(b",").map_err(io)?;
        }
        self.first = false;
        serde_json::to_writer(&mut self.out, result).map_err(io)
    }

    /// Closes the array and the object, and flushes.
    pub fn finish(mut self) -> Result<(), BatchError> {
        self.out.write_all(b"]}\n").map_err(io)?;
        self.out.flush().map_err(io)
    }
}

/// `Ok` when every number of `values` is finite; otherwise the quantity's name.
pub fn finite<'a>(name: &str, values: impl IntoIterator<Item = &'a f64>) -> Result<(), String> {
    if values.into_iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!("{name} is not finite (the inputs are beyond what double precision can answer)"))
    }
}

/// Exactly `N` numbers, or a message naming the field and the count.
pub fn fixed<const N: usize>(name: &str, values: &[f64]) -> Result<[f64; N], String> {
    <[f64; N]>::try_from(values).map_err(|_| format!("{name}: expected {N} numbers, got {}", values.len()))
}

/// A number for a message: plain where it reads well, in exponent notation otherwise.
pub use cdts_core::robot::show_number as show;

/// The Euclidean norm without overflow or underflow on the way (`[1e155, 0, 0, 0]` has norm
/// 1e155, not infinity).
pub fn norm(values: &[f64]) -> f64 {
    let scale = values.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    scale * values.iter().map(|x| (x / scale).powi(2)).sum::<f64>().sqrt()
}

/// The indices of the joints outside their position limits (informative: joint values are
/// evaluated wherever they are).
pub fn outside_limits(q: &[f64], lower: &[f64], upper: &[f64]) -> Vec<usize> {
    (0..q.len()).filter(|&i| q[i] < lower[i] || q[i] > upper[i]).collect()
}

/// Makes the folder `dir` (and its parents) and checks that a file can be created in it, by
/// creating and removing one: a read-only folder or a path through a file fails here, before
/// any work.
pub fn check_output_dir(dir: &std::path::Path) -> Result<(), String> {
    let name = dir.display();
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {name}: {e}"))?;
    let probe = dir.join(format!(".cdts-write-check-{}", std::process::id()));
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
        .map_err(|e| format!("cannot write into {name}: {e}"))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}
