//! `graspspan._graspspan`: the Python layer of graspspan ("Positive Span of
//! Force and Torque Components of Four-Fingered Three-Dimensional
//! Force-Closure Grasps"), one thin module over the kernel's public API:
//! check shapes, read the arrays in one pass ([`input`]), release the GIL and
//! call the kernel on contiguous chunks on several threads ([`batch`]), and
//! write NumPy outputs only when every grasp was accepted. The Python
//! package `graspspan` wraps these functions with their documented
//! signatures.
#![cfg(feature = "extension")]
#![deny(missing_docs)]

pub mod batch;
pub mod input;
mod quality;

use graspspan::{Closure, Error, FilterReport, Span, Vec3};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use batch::{Failure, Located};
use input::{broadcast_shapes, Grasps, Source};

pyo3::create_exception!(
    graspspan,
    InvalidGraspError,
    PyValueError,
    "A grasp of the batch was refused: `grasp` is its index in the batch \
     (a tuple), `contact` the contact (0-3), `reason` one of 'non-finite', \
     'zero normal', 'negative friction'."
);

/// A read-only borrow of a float32 or float64 NumPy array.
enum Borrowed<'py> {
    F32(PyReadonlyArrayDyn<'py, f32>),
    F64(PyReadonlyArrayDyn<'py, f64>),
}

impl<'py> Borrowed<'py> {
    fn of(name: &str, obj: &Bound<'py, PyAny>) -> PyResult<Borrowed<'py>> {
        if let Ok(a) = obj.cast::<PyArrayDyn<f32>>() {
            return Ok(Borrowed::F32(a.try_readonly()?));
        }
        if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
            return Ok(Borrowed::F64(a.try_readonly()?));
        }
        Err(PyTypeError::new_err(format!(
            "{name}: expected a float32 or float64 NumPy array in native byte order"
        )))
    }

    fn shape(&self) -> &[usize] {
        match self {
            Borrowed::F32(a) => a.shape(),
            Borrowed::F64(a) => a.shape(),
        }
    }

    fn source<const K: usize>(&self, batch: &[usize], grasp: &[usize]) -> Option<Source<'_, K>> {
        match self {
            Borrowed::F32(a) => Source::new(&a.as_array(), batch, grasp),
            Borrowed::F64(a) => Source::new(&a.as_array(), batch, grasp),
        }
    }
}

/// The three borrowed inputs and their batch shape.
struct Batch<'py> {
    positions: Borrowed<'py>,
    normals: Borrowed<'py>,
    mu: Borrowed<'py>,
    shape: Vec<usize>,
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [d] => format!("({d},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

impl<'py> Batch<'py> {
    /// Borrows the arrays and checks their shapes: `(..., 4, 3)`,
    /// `(..., 4, 3)` and `(..., 4)` (or a scalar `mu`; a trailing 1
    /// broadcasts), with leading dimensions that broadcast.
    fn new(
        positions: &Bound<'py, PyAny>,
        normals: &Bound<'py, PyAny>,
        mu: &Bound<'py, PyAny>,
    ) -> PyResult<Batch<'py>> {
        let positions = Borrowed::of("positions", positions)?;
        let normals = Borrowed::of("normals", normals)?;
        let mu = Borrowed::of("mu", mu)?;
        let vectors = |name: &str, a: &Borrowed<'_>| -> PyResult<Vec<usize>> {
            match a.shape() {
                [outer @ .., 4, 3] => Ok(outer.to_vec()),
                s => Err(PyValueError::new_err(format!(
                    "{name} must have shape (..., 4, 3), got {}",
                    shape_text(s)
                ))),
            }
        };
        let p_lead = vectors("positions", &positions)?;
        let n_lead = vectors("normals", &normals)?;
        let mu_lead = match mu.shape() {
            [] => Vec::new(),
            [outer @ .., 4 | 1] => outer.to_vec(),
            s => {
                return Err(PyValueError::new_err(format!(
                    "mu must be a scalar or have shape (..., 4), got {}",
                    shape_text(s)
                )))
            }
        };
        let shape = broadcast_shapes(&[&p_lead, &n_lead, &mu_lead]).ok_or_else(|| {
            PyValueError::new_err(format!(
                "shapes do not broadcast: positions {}, normals {}, mu {}",
                shape_text(positions.shape()),
                shape_text(normals.shape()),
                shape_text(mu.shape())
            ))
        })?;
        Ok(Batch {
            positions,
            normals,
            mu,
            shape,
        })
    }

    fn len(&self) -> usize {
        self.shape.iter().product()
    }

    fn grasps(&self) -> PyResult<Grasps<'_>> {
        let unbroadcast = || PyValueError::new_err("inputs do not broadcast to the batch shape");
        Ok(Grasps {
            positions: self
                .positions
                .source(&self.shape, &[4, 3])
                .ok_or_else(unbroadcast)?,
            normals: self
                .normals
                .source(&self.shape, &[4, 3])
                .ok_or_else(unbroadcast)?,
            mu: self.mu.source(&self.shape, &[4]).ok_or_else(unbroadcast)?,
            len: self.len(),
        })
    }

    /// `answer` of every grasp, on `threads` threads ([`batch::thread_count`])
    /// with the GIL released; the first grasp that fails raises its error.
    fn map<R, F>(&self, py: Python<'_>, threads: usize, fill: R, answer: F) -> PyResult<Vec<R>>
    where
        R: Clone + Send,
        F: Fn(&graspspan::Grasp) -> Result<R, Error> + Sync,
    {
        let grasps = self.grasps()?;
        let mut out = vec![fill; grasps.len];
        let threads = batch::thread_count(threads, grasps.len);
        py.detach(|| batch::map_all(&grasps, &mut out, threads, &answer))
            .map_err(|e| self.error(py, e))?;
        Ok(out)
    }

    /// `values` (`per_grasp` of them per grasp) as an array of shape
    /// `batch + trailing`.
    fn array<'a, T: numpy::Element>(
        &self,
        py: Python<'a>,
        values: Vec<T>,
        trailing: &[usize],
    ) -> PyResult<Bound<'a, PyArrayDyn<T>>> {
        let shape: Vec<usize> = self.shape.iter().chain(trailing).copied().collect();
        PyArray1::from_vec(py, values).reshape(shape)
    }

    /// The Python exception of a batch that was not answered.
    fn error(&self, py: Python<'_>, failure: Failure) -> PyErr {
        match failure {
            Failure::Grasp(located) => self.grasp_error(py, located),
            Failure::NoThread => {
                PyRuntimeError::new_err("the operating system could not start a worker thread")
            }
        }
    }

    /// Grasp `flat`'s index in the batch shape, as printed in errors: `7`
    /// for a 1-d batch, `(2, 1)` otherwise.
    fn grasp_text(&self, flat: usize) -> String {
        let index = unravel(flat, &self.shape);
        match index.as_slice() {
            [i] => i.to_string(),
            _ => shape_text(&index),
        }
    }

    /// The error naming the grasp (its index in the batch shape), the
    /// contact and the reason.
    fn grasp_error(&self, py: Python<'_>, located: Located) -> PyErr {
        let index = unravel(located.grasp, &self.shape);
        let grasp = self.grasp_text(located.grasp);
        let (contact, reason) = match located.error {
            Error::NonFinite { contact } => (Some(contact), "non-finite"),
            Error::ZeroNormal { contact } => (Some(contact), "zero normal"),
            Error::NegativeFriction { contact } => (Some(contact), "negative friction"),
            _ => (None, "refused"),
        };
        let err = InvalidGraspError::new_err(format!("grasp {grasp}, {}", located.error));
        let value = err.value(py);
        let attributes = PyTuple::new(py, &index).and_then(|t| {
            value.setattr("grasp", t)?;
            value.setattr("contact", contact)?;
            value.setattr("reason", reason)
        });
        match attributes {
            Ok(()) => err,
            Err(e) => e,
        }
    }
}

/// The C-order multi-index of flat index `i` in `shape`.
fn unravel(mut i: usize, shape: &[usize]) -> Vec<usize> {
    let mut index = vec![0; shape.len()];
    for (k, &d) in index.iter_mut().zip(shape).rev() {
        if d > 0 {
            *k = i % d;
            i /= d;
        }
    }
    index
}

fn components(v: Vec3) -> [f32; 3] {
    [v.x, v.y, v.z]
}

/// Section III's filter on every grasp: `False` proves "not force closure".
#[pyfunction]
fn filter<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    threads: usize,
) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
    let batch = Batch::new(positions, normals, mu)?;
    let grasps = batch.grasps()?;
    let mut passes = vec![false; grasps.len];
    let threads = batch::thread_count(threads, grasps.len);
    py.detach(|| batch::filter_all(&grasps, &mut passes, threads))
        .map_err(|e| batch.error(py, e))?;
    batch.array(py, passes, &[])
}

/// All five tests (Sections IV and V) with their certificates: forces,
/// torques, force certificate, torque certificates (zeros where a test
/// spans).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn filter_report<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    threads: usize,
) -> PyResult<Bound<'py, PyTuple>> {
    let batch = Batch::new(positions, normals, mu)?;
    let spans = FilterReport {
        forces: Span::Spans,
        torques: [Span::Spans; 4],
    };
    let reports = batch.map(py, threads, spans, graspspan::filter_report)?;
    let n = reports.len();
    let (mut forces, mut torques) = (Vec::with_capacity(n), Vec::with_capacity(4 * n));
    let (mut force_cert, mut torque_certs) =
        (Vec::with_capacity(3 * n), Vec::with_capacity(12 * n));
    let certificate = |s: &Span| components(s.certificate().unwrap_or(Vec3::ZERO));
    for r in &reports {
        forces.push(r.forces.spans());
        force_cert.extend(certificate(&r.forces));
        for t in &r.torques {
            torques.push(t.spans());
            torque_certs.extend(certificate(t));
        }
    }
    PyTuple::new(
        py,
        [
            batch.array(py, forces, &[])?.into_any(),
            batch.array(py, torques, &[4])?.into_any(),
            batch.array(py, force_cert, &[3])?.into_any(),
            batch.array(py, torque_certs, &[4, 3])?.into_any(),
        ],
    )
}

/// The exact complete test (GJK on the wrench disks after the filter):
/// proven verdicts (`True` only for a proven force closure), the three-way
/// verdict codes (0 not, 1 force closure, 2 undecided), the wrench
/// certificates of the "not" answers and the closure witnesses of the
/// "force closure" answers (zeros elsewhere).
#[pyfunction]
fn force_closure<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    threads: usize,
) -> PyResult<Bound<'py, PyTuple>> {
    let batch = Batch::new(positions, normals, mu)?;
    let answers = batch.map(py, threads, Closure::Undecided, graspspan::force_closure)?;
    let n = answers.len();
    let mut closure = Vec::with_capacity(n);
    let mut verdict = Vec::with_capacity(n);
    let (mut force, mut torque, mut origin) = (
        Vec::with_capacity(3 * n),
        Vec::with_capacity(3 * n),
        Vec::with_capacity(3 * n),
    );
    let (mut contacts, mut forces) = (Vec::with_capacity(7 * n), Vec::with_capacity(21 * n));
    let mut extras = Vec::with_capacity(n);
    let (mut extra_contacts, mut extra_forces, mut extra_weights) = (
        Vec::with_capacity(5 * n),
        Vec::with_capacity(15 * n),
        Vec::with_capacity(5 * n),
    );
    for a in &answers {
        closure.push(a.is_force_closure());
        verdict.push(a.verdict() as u8);
        let c = a.certificate();
        force.extend(components(c.map_or(Vec3::ZERO, |c| c.force)));
        torque.extend(components(c.map_or(Vec3::ZERO, |c| c.torque)));
        origin.extend(components(c.map_or(Vec3::ZERO, |c| c.origin)));
        let w = a.witness();
        // Contact indices are below 4 by construction.
        contacts.extend(w.map_or([0; 7], |w| w.contacts.map(|i| i as u8)));
        for f in w.map_or([Vec3::ZERO; 7], |w| w.forces) {
            forces.extend(components(f));
        }
        // At most five extras, each at a contact below 4.
        extras.push(w.map_or(0, |w| w.extras as u8));
        extra_contacts.extend(w.map_or([0; 5], |w| w.extra_contacts.map(|i| i as u8)));
        for f in w.map_or([Vec3::ZERO; 5], |w| w.extra_forces) {
            extra_forces.extend(components(f));
        }
        extra_weights.extend(w.map_or([0.0; 5], |w| w.extra_weights));
    }
    PyTuple::new(
        py,
        [
            batch.array(py, closure, &[])?.into_any(),
            batch.array(py, verdict, &[])?.into_any(),
            batch.array(py, force, &[3])?.into_any(),
            batch.array(py, torque, &[3])?.into_any(),
            batch.array(py, origin, &[3])?.into_any(),
            batch.array(py, contacts, &[7])?.into_any(),
            batch.array(py, forces, &[7, 3])?.into_any(),
            batch.array(py, extras, &[])?.into_any(),
            batch.array(py, extra_contacts, &[5])?.into_any(),
            batch.array(py, extra_forces, &[5, 3])?.into_any(),
            batch.array(py, extra_weights, &[5])?.into_any(),
        ],
    )
}

/// The paper's linearized baseline: GJK on `facets`-sided pyramids inscribed
/// in the cones. `True` implies force closure.
#[pyfunction]
fn force_closure_gjk<'py>(
    py: Python<'py>,
    positions: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    facets: i64,
    threads: usize,
) -> PyResult<Bound<'py, PyArrayDyn<bool>>> {
    let range = graspspan::closure::baseline::FACETS;
    let facets = u32::try_from(facets)
        .ok()
        .filter(|f| range.contains(f))
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "facets = {facets}: expected {} to {} pyramid facets",
                range.start(),
                range.end()
            ))
        })?;
    let batch = Batch::new(positions, normals, mu)?;
    let baseline = |g: &graspspan::Grasp| {
        graspspan::force_closure_gjk(g, facets).map(|c| c.is_force_closure())
    };
    let closure = batch.map(py, threads, false, baseline)?;
    batch.array(py, closure, &[])
}

/// The extension module.
#[pymodule]
fn _graspspan(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("GRASPSPAN_KERNEL_VERSION"))?;
    m.add("InvalidGraspError", m.py().get_type::<InvalidGraspError>())?;
    m.add_function(wrap_pyfunction!(filter, m)?)?;
    m.add_function(wrap_pyfunction!(filter_report, m)?)?;
    m.add_function(wrap_pyfunction!(force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(force_closure_gjk, m)?)?;
    m.add_function(wrap_pyfunction!(quality::quality, m)?)?;
    Ok(())
}
