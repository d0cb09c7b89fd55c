//! What every Python evaluation shares: a kernel writes named, fixed-shape fields of one
//! configuration into flat row-major slices; one configuration or a batch (on all cores, the
//! configurations split into chunks, each with its own state) fill them alike, so a batch is
//! the single evaluation repeated, bit for bit.

use rayon::prelude::*;

/// A named output of one configuration, with its shape (row-major).
#[derive(Clone, Copy, Debug)]
pub struct Field {
    pub name: &'static str,
    dims: [usize; 2],
    ndim: usize,
}

impl Field {
    /// A field of one or two dimensions.
    pub fn new(name: &'static str, shape: &[usize]) -> Self {
        let mut dims = [1; 2];
        dims[..shape.len()].copy_from_slice(shape);
        Field { name, dims, ndim: shape.len() }
    }

    pub fn shape(&self) -> &[usize] {
        &self.dims[..self.ndim]
    }

    pub fn len(&self) -> usize {
        self.shape().iter().product()
    }
}

/// Why a kernel call failed: its input (`ValueError`), or memory for its results
/// (`MemoryError`).
#[derive(Debug)]
pub enum Failure {
    Input(String),
    Memory(String),
}

impl From<String> for Failure {
    fn from(message: String) -> Self {
        Failure::Input(message)
    }
}

impl From<Failure> for pyo3::PyErr {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Input(m) => crate::convert::value_error(m),
            Failure::Memory(m) => crate::convert::memory_error(m),
        }
    }
}

/// A computation over configurations of a fixed length.
pub trait Kernel: Sync {
    /// A reusable workspace.
    type State: Send;
    fn new_state(&self) -> Self::State;
    /// The configuration's length.
    fn input_len(&self) -> usize;
    /// The outputs, in the order [`Kernel::write`] fills them.
    fn fields(&self) -> Vec<Field>;
    /// Evaluates `q` into one slice per field.
    fn write(&self, state: &mut Self::State, q: &[f64], out: &mut [&mut [f64]]) -> Result<(), String>;
}

/// The outputs of `count` configurations: one flat buffer per field, or (`packed`, one
/// configuration) every field one after the other in a single buffer.
pub struct Outputs {
    pub fields: Vec<Field>,
    pub buffers: Vec<Vec<f64>>,
    pub packed: bool,
}

fn check_len(k: &impl Kernel, q: &[f64], index: Option<usize>) -> Result<(), String> {
    let n = k.input_len();
    if q.len() == n {
        return Ok(());
    }
    let at = index.map_or(String::new(), |i| format!("configuration {i}: "));
    Err(format!("{at}expected {n} joint values, found {}", q.len()))
}

/// One configuration.
pub fn single<K: Kernel>(kernel: &K, state: &mut K::State, q: &[f64]) -> Result<Outputs, String> {
    check_len(kernel, q, None)?;
    let fields = kernel.fields();
    // One allocation for all fields (an evaluation is a microsecond; fourteen allocations show).
    let mut data = vec![0.0; fields.iter().map(Field::len).sum()];
    let mut slices: Vec<&mut [f64]> = Vec::with_capacity(fields.len());
    let mut rest = data.as_mut_slice();
    for f in &fields {
        let (head, tail) = rest.split_at_mut(f.len());
        slices.push(head);
        rest = tail;
    }
    kernel.write(state, q, &mut slices)?;
    Ok(Outputs { fields, buffers: vec![data], packed: true })
}

/// Configurations per parallel task: large enough to amortise a task, small enough to balance.
const CHUNK: usize = 256;

/// `count` configurations stored row after row in `q` (each `input_len` long), on all cores.
/// The first failing configuration's error is returned, with its index.
pub fn batch<K: Kernel>(kernel: &K, q: &[f64], count: usize) -> Result<Outputs, Failure> {
    let n = kernel.input_len();
    if Some(q.len()) != n.checked_mul(count) {
        return Err(format!("expected {count} configurations of {n} joint values, found {} values", q.len()).into());
    }
    let fields = kernel.fields();
    let mut buffers: Vec<Vec<f64>> =
        fields.iter().map(|f| large_buffer(f.len().checked_mul(count), f.name)).collect::<Result<_, _>>()?;
    let mut slices: Vec<&mut [f64]> = buffers.iter_mut().map(|b| b.as_mut_slice()).collect();
    batch_into(kernel, q, count, &fields, &mut slices)?;
    Ok(Outputs { fields, buffers, packed: false })
}

/// [`batch`] into given buffers, one per field of `count` x the field's length (`out=`: a
/// batch loop that reuses its arrays touches no fresh memory).
pub fn batch_into<K: Kernel>(
    kernel: &K,
    q: &[f64],
    count: usize,
    fields: &[Field],
    buffers: &mut [&mut [f64]],
) -> Result<(), String> {
    let n = kernel.input_len();
    if q.len() != n * count || buffers.len() != fields.len() {
        return Err(format!("expected {count} configurations of {n} joint values, found {} values", q.len()));
    }
    let chunks = count.div_ceil(CHUNK);
    // The chunk c of every field's buffer, gathered per chunk.
    let mut per_chunk: Vec<Vec<&mut [f64]>> = (0..chunks).map(|_| Vec::with_capacity(fields.len())).collect();
    for (buffer, field) in buffers.iter_mut().zip(fields) {
        if buffer.len() != field.len() * count {
            return Err(format!(
                "out: field {} holds {} values, expected {}",
                field.name,
                buffer.len(),
                field.len() * count
            ));
        }
        if field.len() == 0 {
            // A field of no values (a Jacobian of a chain without joints): an empty slice per chunk.
            per_chunk.iter_mut().for_each(|c| c.push(&mut []));
            continue;
        }
        for (c, slice) in buffer.chunks_mut(CHUNK * field.len()).enumerate() {
            per_chunk[c].push(slice);
        }
    }
    let lens: Vec<usize> = fields.iter().map(Field::len).collect();
    per_chunk.into_par_iter().enumerate().try_for_each(|(c, mut slices)| {
        let mut state = kernel.new_state();
        let first = c * CHUNK;
        for k in 0..CHUNK.min(count - first) {
            let index = first + k;
            let qk = &q[index * n..(index + 1) * n];
            let mut views: Vec<&mut [f64]> =
                slices.iter_mut().zip(&lens).map(|(s, &len)| &mut s[k * len..(k + 1) * len]).collect();
            kernel.write(&mut state, qk, &mut views).map_err(|e| format!("configuration {index}: {e}"))?;
        }
        Ok::<(), String>(())
    })
}

/// A zeroed buffer of `len` values (lazily zeroed pages, as `vec![0.0; len]`), or `MemoryError`
/// where it does not fit (instead of the abort of a failed allocation). Beyond a few megabytes
/// its pages are asked to be huge pages (`madvise(MADV_HUGEPAGE)`, where the kernel grants them
/// only on request): on this machine kind a first touch costs about 1 µs per 4 KiB page, more
/// than the kinematics of a configuration.
fn large_buffer(len: Option<usize>, name: &str) -> Result<Vec<f64>, Failure> {
    let too_large = || Failure::Memory(format!("the results' {name} do not fit in memory ({len:?} values)"));
    let len = len.ok_or_else(too_large)?;
    let buffer = match len {
        0 => Vec::new(),
        _ => {
            let layout = std::alloc::Layout::array::<f64>(len).map_err(|_| too_large())?;
            // SAFETY: a non-zero layout; a null pointer is a failed allocation, handled. The
            // memory is zeroed, which is a valid f64 (0.0), and the Vec takes it with the same
            // layout it frees with.
            let ptr = unsafe { std::alloc::alloc_zeroed(layout) } as *mut f64;
            if ptr.is_null() {
                return Err(Failure::Memory(format!(
                    "the results' {name} need {:.1} GB, more than there is memory",
                    len as f64 * 8e-9
                )));
            }
            unsafe { Vec::from_raw_parts(ptr, len, len) }
        }
    };
    #[cfg(target_os = "linux")]
    {
        const HUGE: usize = 2 << 20;
        let (start, bytes) = (buffer.as_ptr() as usize, len * std::mem::size_of::<f64>());
        let first = start.div_ceil(HUGE) * HUGE;
        let end = (start + bytes) / HUGE * HUGE;
        if end > first {
            // SAFETY: the range lies inside `buffer`'s allocation; MADV_HUGEPAGE changes how its
            // pages are backed, never their contents (zero, as calloc left them).
            unsafe {
                libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE);
            }
        }
    }
    Ok(buffer)
}
