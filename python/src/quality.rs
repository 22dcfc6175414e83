//! The grasp quality measure (the Ferrari–Canny L1 measure ε as a certified
//! interval, the kernel's `quality`) on batches: per-grasp parameters
//! broadcast to the batch, one boxed [`QualityWorkspace`] per thread (so
//! worker threads need no large stack), outputs written only when every
//! grasp was answered.

use graspspan::{quality_in, Grasp, Quality, QualityConfig, QualityError, QualityWorkspace, Vec3};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::batch::{self, Failure, Located};
use crate::input::Source;
use crate::{shape_text, Batch, Borrowed};

/// Fewest grasps per thread when the thread count is left to the library:
/// a grasp's interval (tens of microseconds) costs more than starting a
/// thread and making its workspace.
const MIN_GRASPS_PER_THREAD: usize = 4;

/// The optional per-grasp parameters, borrowed from their arrays.
struct Parameters<'py> {
    center: Option<Borrowed<'py>>,
    torque_scale: Option<Borrowed<'py>>,
}

/// `values` broadcast to the batch shape followed by `grasp`, or a
/// `ValueError` naming the parameter.
fn broadcast<'a, const K: usize>(
    name: &str,
    values: &'a Borrowed<'_>,
    batch: &[usize],
    grasp: &[usize],
) -> PyResult<Source<'a, K>> {
    values.source(batch, grasp).ok_or_else(|| {
        let wanted: Vec<usize> = batch.iter().chain(grasp).copied().collect();
        PyValueError::new_err(format!(
            "{name} of shape {} does not broadcast to {}",
            shape_text(values.shape()),
            shape_text(&wanted)
        ))
    })
}

/// The kernel's defaults for `grasp` ([`QualityConfig::for_grasp`]) with the
/// caller's values where given.
fn config(
    grasp: &Grasp,
    center: Option<[f32; 3]>,
    torque_scale: Option<f32>,
    tolerance: f32,
    max_iterations: Option<u32>,
) -> QualityConfig {
    let mut config = QualityConfig::for_grasp(grasp);
    if let Some([x, y, z]) = center {
        config.center = Vec3::new(x, y, z);
    }
    if let Some(s) = torque_scale {
        config.torque_scale = s;
    }
    config.tolerance = tolerance;
    if let Some(m) = max_iterations {
        config.max_iterations = m;
    }
    config
}

/// The Python exception of a quality batch that was not answered: a bad
/// grasp is an `InvalidGraspError`, a bad parameter a `ValueError`, each
/// naming the grasp.
fn failure_error(batch: &Batch<'_>, py: Python<'_>, failure: Failure<QualityError>) -> PyErr {
    match failure {
        Failure::NoThread => batch.error(py, Failure::NoThread),
        Failure::Grasp(Located {
            grasp,
            error: QualityError::Grasp(error),
        }) => batch.grasp_error(py, Located { grasp, error }),
        Failure::Grasp(Located { grasp, error }) => {
            PyValueError::new_err(format!("grasp {}, {error}", batch.grasp_text(grasp)))
        }
    }
}

/// The certified interval of ε per grasp: lower, upper, force closure, exit
/// (`QualityExit` as `u32`), iterations, direction `(..., 6)`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn quality<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    center: Option<&Bound<'py, PyAny>>,
    torque_scale: Option<&Bound<'py, PyAny>>,
    tolerance: f64,
    max_iterations: Option<i64>,
    threads: usize,
) -> PyResult<Bound<'py, PyTuple>> {
    let max_iterations = max_iterations
        .map(|m| {
            u32::try_from(m).map_err(|_| {
                PyValueError::new_err(format!(
                    "max_iterations = {m}: expected None or 0 to {}",
                    u32::MAX
                ))
            })
        })
        .transpose()?;
    let batch = Batch::new(positions, normals, mu)?;
    let parameters = Parameters {
        center: center.map(|c| Borrowed::of("center", c)).transpose()?,
        torque_scale: torque_scale
            .map(|s| Borrowed::of("torque_scale", s))
            .transpose()?,
    };
    let grasps = batch.grasps()?;
    let center = match &parameters.center {
        Some(c) => Some(broadcast::<3>("center", c, &batch.shape, &[3])?),
        None => None,
    };
    let scale = match &parameters.torque_scale {
        Some(s) => Some(broadcast::<1>("torque_scale", s, &batch.shape, &[])?),
        None => None,
    };
    // Rounded to the kernel's precision; a value that rounds to 0 or
    // overflows is refused by the kernel.
    let tolerance = tolerance as f32;
    let mut answers: Vec<Option<Quality>> = vec![None; grasps.len];
    let threads = batch::thread_count_for(threads, grasps.len, MIN_GRASPS_PER_THREAD);
    let answer = |workspace: &mut Box<QualityWorkspace>, i: usize, g: &Grasp| {
        let config = config(
            g,
            center.as_ref().map(|c| c.get(i)),
            scale.as_ref().map(|s| s.get(i)[0]),
            tolerance,
            max_iterations,
        );
        quality_in(workspace, g, &config).map(Some)
    };
    let workspace = || Box::new(QualityWorkspace::new());
    py.detach(|| batch::map_all_with(&grasps, &mut answers, threads, workspace, answer))
        .map_err(|e| failure_error(&batch, py, e))?;
    outputs(py, &batch, &answers)
}

/// The answers as the six output arrays.
fn outputs<'py>(
    py: Python<'py>,
    batch: &Batch<'_>,
    answers: &[Option<Quality>],
) -> PyResult<Bound<'py, PyTuple>> {
    let n = answers.len();
    let (mut lower, mut upper) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let (mut closure, mut exit) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let (mut iterations, mut direction) = (Vec::with_capacity(n), Vec::with_capacity(6 * n));
    // Every slot holds an answer once the batch succeeded; an empty slot
    // would read as the conservative [0, 0] with no verdict of closure.
    for q in answers {
        lower.push(q.map_or(0.0f32, |q| q.lower));
        upper.push(q.map_or(0.0f32, |q| q.upper));
        closure.push(q.is_some_and(|q| q.force_closure));
        exit.push(q.map_or(0u32, |q| q.exit as u32));
        iterations.push(q.map_or(0u32, |q| q.iterations));
        direction.extend(q.map_or([0.0f32; 6], |q| q.direction));
    }
    let arrays: [Bound<'py, PyAny>; 6] = [
        batch.array(py, lower, &[])?.into_any(),
        batch.array(py, upper, &[])?.into_any(),
        batch.array(py, closure, &[])?.into_any(),
        batch.array(py, exit, &[])?.into_any(),
        batch.array(py, iterations, &[])?.into_any(),
        batch.array::<f32>(py, direction, &[6])?.into_any(),
    ];
    PyTuple::new(py, arrays)
}
