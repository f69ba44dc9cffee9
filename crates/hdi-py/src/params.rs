//! `hdi.Params`: a parameter set read and written by the dotted SI keys of the command
//! line (`surface.rms`, `slider.pads[0].x`).
//!
//! A value set from Python becomes the TOML text that `--set KEY=VALUE` parses (floats
//! in shortest round-trip form, so the bits are kept; booleans `true`/`false`; strings
//! quoted; lists and dicts as inline arrays and tables) and is laid over the current
//! set by `hdi::config::load_over`, the command line's own reader: the same checks, the
//! same one-line messages (less their `--set KEY=VALUE: ` origin, which a Python user
//! did not type). A value is read back by `hdi::config::get`, whose key parser is the
//! one of `--set`.

use std::path::PathBuf;

use hdi::config::{self, format_value, load_over};
use hdi::slider::Params;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::errors::{Kind, config_err, err};

/// Every parameter of one run, in SI units, by the dotted keys of the command line
/// (`hdi params` lists them).
#[pyclass(module = "hdi", name = "Params", eq)]
#[derive(Clone, PartialEq)]
pub struct PyParams {
    /// The Rust parameter set.
    pub inner: Params,
}

/// The parameters as a TOML table (unset optional keys absent; a seed above 2^63 − 1
/// as 0: see [`big_seed`]).
fn table_of(params: &Params) -> PyResult<toml::Table> {
    toml::Table::try_from(tomlable(params)).map_err(|e| {
        err(
            Kind::Config,
            format!("the parameters cannot be written as TOML: {e}"),
        )
    })
}

/// The key of the random surface's seed, a `u64`.
const SEED: &str = "surface.seed";

/// A seed that a config cannot hold: TOML integers stop at 2^63 − 1, and half of a
/// study's run seeds (SplitMix64) lie above. Such a seed is kept aside while the rest
/// of the set goes through the config reader, and given back after.
fn big_seed(params: &Params) -> Option<u64> {
    (params.surface.seed > i64::MAX as u64).then_some(params.surface.seed)
}

/// `params` with a seed that TOML cannot hold set to 0 (see [`big_seed`]).
fn tomlable(params: &Params) -> Params {
    let mut p = params.clone();
    if big_seed(params).is_some() {
        p.surface.seed = 0;
    }
    p
}

/// The command line's error for an unknown `key`: the message of the key parser that
/// `--set` and `hdi::config::get` share.
fn unknown_key(params: &Params, key: &str) -> PyErr {
    match config::get(params, key) {
        Err(e) => config_err(&e, &[]),
        Ok(_) => err(Kind::UnknownKey, format!("unknown key {key}")),
    }
}

/// The value at `key` (by `hdi::config::get`, the parser of `--set`), `None` for an
/// optional key left unset.
fn get_value(params: &Params, key: &str) -> PyResult<Option<toml::Value>> {
    config::get(params, key).map_err(|e| config_err(&e, &[]))
}

/// A TOML value as a Python object: float, int, bool, str, list, dict.
fn to_py(py: Python<'_>, v: &toml::Value) -> PyResult<Py<PyAny>> {
    Ok(match v {
        toml::Value::Float(x) => PyFloat::new(py, *x).into_any().unbind(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any().unbind(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any().unbind(),
        toml::Value::String(s) => PyString::new(py, s).into_any().unbind(),
        toml::Value::Datetime(d) => PyString::new(py, &d.to_string()).into_any().unbind(),
        toml::Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_py(py, item)?)?;
            }
            list.into_any().unbind()
        }
        toml::Value::Table(t) => {
            let dict = PyDict::new(py);
            for (k, item) in t {
                dict.set_item(k, to_py(py, item)?)?;
            }
            dict.into_any().unbind()
        }
    })
}

/// A Python value as the TOML value it stands for; `None` for Python's `None` (unset).
///
/// bool, int (and anything with `__index__`, such as NumPy integers), float (and
/// anything with `__float__`, such as NumPy floats), str and `os.PathLike`, and lists,
/// tuples and dicts of them.
fn from_py(key: &str, obj: &Bound<'_, PyAny>) -> PyResult<Option<toml::Value>> {
    if obj.is_none() {
        return Ok(None);
    }
    let value = if let Ok(b) = obj.cast::<PyBool>() {
        toml::Value::Boolean(b.is_true())
    } else if obj.is_instance_of::<PyInt>() {
        toml::Value::Integer(obj.extract().map_err(|_| {
            err(
                Kind::Config,
                format!(
                    "{key}: {} is out of the range of a config integer (-2^63 to 2^63 - 1)",
                    obj.str()
                        .map_or_else(|_| "the value".into(), |s| s.to_string())
                ),
            )
        })?)
    } else if obj.is_instance_of::<PyFloat>() {
        toml::Value::Float(obj.extract::<f64>()?)
    } else if let Ok(s) = obj.cast::<PyString>() {
        toml::Value::String(s.extract::<String>()?)
    } else if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for item in obj.try_iter()? {
            match from_py(key, &item?)? {
                Some(v) => items.push(v),
                None => {
                    return Err(PyTypeError::new_err(format!(
                        "{key}: None cannot stand inside a list"
                    )));
                }
            }
        }
        toml::Value::Array(items)
    } else if let Ok(d) = obj.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, v) in d.iter() {
            let k: String = k.extract().map_err(|_| {
                PyTypeError::new_err(format!("{key}: the keys of a dict value must be str"))
            })?;
            if let Some(v) = from_py(key, &v)? {
                t.insert(k, v);
            }
        }
        toml::Value::Table(t)
    } else if let Some(i) = obj
        .hasattr("__index__")?
        .then(|| obj.extract::<i64>().ok())
        .flatten()
    {
        // NumPy integers (and 0-d integer arrays).
        toml::Value::Integer(i)
    } else if let Some(x) = obj
        .hasattr("__float__")?
        .then(|| obj.extract::<f64>().ok())
        .flatten()
    {
        // NumPy float32 and 0-d float arrays (float64 is a float).
        toml::Value::Float(x)
    } else if let Ok(path) = obj.extract::<PathBuf>() {
        // os.PathLike.
        toml::Value::String(path.to_string_lossy().into_owned())
    } else {
        return Err(PyTypeError::new_err(format!(
            "{key}: a value of type {} is not a parameter value (float, int, bool, str, \
             path, or a list or dict of them)",
            obj.get_type().name()?
        )));
    };
    Ok(Some(value))
}

/// `params` with `items` (dotted key, Python value) laid over it, validated as a whole:
/// the first bad key or value raises, and nothing is changed.
fn apply(params: &Params, items: &[(String, Bound<'_, PyAny>)]) -> PyResult<Params> {
    let mut base = tomlable(params);
    let mut seed = big_seed(params);
    let mut unset = Vec::new();
    let mut sets = Vec::new();
    for (key, obj) in items {
        if key.trim() == SEED {
            // A seed above 2^63 − 1 is set aside (see `big_seed`); a smaller one goes
            // through the reader like any value.
            seed = obj.extract::<u64>().ok().filter(|&s| s > i64::MAX as u64);
            if seed.is_some() {
                continue;
            }
        }
        if key.trim().is_empty() || key.contains('=') {
            return Err(err(
                Kind::UnknownKey,
                format!(
                    "unknown key {key:?}: expected a dotted key such as surface.rms or slider.pads[0].x"
                ),
            ));
        }
        match from_py(key, obj)? {
            Some(v) => sets.push(format!("{}={}", key.trim(), format_value(&v))),
            None => unset.push(key.trim().to_owned()),
        }
    }
    for key in &unset {
        // None unsets an optional key; the library names a key that is not one.
        base = config::unset(&base, key).map_err(|e| config_err(&e, &[]))?;
    }
    let mut out = load_over(&base, None, &sets, &[]).map_err(|e| config_err(&e, &sets))?;
    if let Some(s) = seed {
        out.surface.seed = s;
    }
    Ok(out)
}

/// The (key, value) pairs of an optional mapping and keyword arguments, in order.
fn items_of<'py>(
    mapping: Option<&Bound<'py, PyAny>>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Vec<(String, Bound<'py, PyAny>)>> {
    let mut items = Vec::new();
    if let Some(m) = mapping {
        let pairs = match m.cast::<PyDict>() {
            Ok(d) => d.items().into_any(),
            Err(_) => m.call_method0("items")?,
        };
        for pair in pairs.try_iter()? {
            let (k, v): (String, Bound<'py, PyAny>) = pair?.extract()?;
            items.push((k, v));
        }
    }
    if let Some(kw) = kwargs {
        for (k, v) in kw.iter() {
            items.push((k.extract()?, v));
        }
    }
    Ok(items)
}

#[pymethods]
impl PyParams {
    /// The baseline (model.md §10) with the dotted keys of `mapping` and `kwargs` set.
    #[new]
    #[pyo3(signature = (mapping=None, /, **kwargs))]
    fn py_new(
        mapping: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let items = items_of(mapping, kwargs)?;
        Ok(PyParams {
            inner: apply(&Params::paper_baseline(), &items)?,
        })
    }

    /// Reads a config file as `hdi simulate --config` does: its keys over `base` (the
    /// baseline by default).
    #[staticmethod]
    #[pyo3(signature = (path, base=None))]
    fn from_toml(path: PathBuf, base: Option<PyRef<'_, PyParams>>) -> PyResult<Self> {
        let base = base.map_or_else(Params::paper_baseline, |b| b.inner.clone());
        let inner = load_over(&base, Some(&path), &[], &[]).map_err(|e| config_err(&e, &[]))?;
        Ok(PyParams { inner })
    }

    /// The value of `key`: float, int, bool or str (a list of dicts for `slider.pads`);
    /// `None` for an optional key left unset.
    fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        if key.trim() == SEED {
            return Ok(self
                .inner
                .surface
                .seed
                .into_pyobject(py)?
                .into_any()
                .unbind());
        }
        match get_value(&self.inner, key)? {
            Some(v) => to_py(py, &v),
            None => Ok(py.None()),
        }
    }

    /// Sets `key` (`None` unsets an optional key).
    fn __setitem__(&mut self, key: String, value: Bound<'_, PyAny>) -> PyResult<()> {
        self.inner = apply(&self.inner, &[(key, value)])?;
        Ok(())
    }

    /// Sets several keys at once; the set is checked as a whole and, on an error,
    /// left as it was.
    #[pyo3(signature = (mapping=None, /, **kwargs))]
    fn set(
        &mut self,
        mapping: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let items = items_of(mapping, kwargs)?;
        self.inner = apply(&self.inner, &items)?;
        Ok(())
    }

    /// A copy with the keys of `mapping` and `kwargs` set.
    #[pyo3(signature = (mapping=None, /, **kwargs))]
    fn replace(
        &self,
        mapping: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let items = items_of(mapping, kwargs)?;
        Ok(PyParams {
            inner: apply(&self.inner, &items)?,
        })
    }

    /// Every dotted key, in the order of `hdi params`.
    #[staticmethod]
    fn keys() -> Vec<String> {
        config::keys().iter().map(config::Key::dotted).collect()
    }

    /// The comment of `key` in `hdi params`: symbol, unit, baseline and valid range.
    #[staticmethod]
    fn describe(key: &str) -> PyResult<String> {
        key.split_once('.')
            .and_then(|(s, n)| config::find(s, n))
            .map(|k| k.doc.clone())
            .ok_or_else(|| unknown_key(&Params::paper_baseline(), key))
    }

    /// Every key and its value (`None` for an unset optional key), flat and in the
    /// order of `hdi params`; `Params(p.to_dict()) == p`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let table = table_of(&self.inner)?;
        let dict = PyDict::new(py);
        for k in config::keys() {
            let v = table
                .get(k.section)
                .and_then(|s| s.get(k.name))
                .map(|v| to_py(py, v))
                .transpose()?;
            dict.set_item(k.dotted(), v)?;
        }
        dict.set_item(SEED, self.inner.surface.seed)?;
        Ok(dict)
    }

    /// The parameters as the commented TOML config of `hdi params`, which
    /// `Params.from_toml` and `hdi simulate --config` read back to the same bits.
    fn to_toml(&self) -> PyResult<String> {
        if let Some(seed) = big_seed(&self.inner) {
            return Err(err(
                Kind::Config,
                format!(
                    "{SEED} = {seed} cannot be written in a config: TOML integers stop at \
                     2^63 - 1 (9223372036854775807)"
                ),
            ));
        }
        Ok(config::params_toml(&self.inner))
    }

    /// The keys whose values differ from the baseline's, as a dict.
    fn changes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let base = table_of(&Params::paper_baseline())?;
        let mine = table_of(&self.inner)?;
        let dict = PyDict::new(py);
        for k in config::keys() {
            let a = base.get(k.section).and_then(|s| s.get(k.name));
            let b = mine.get(k.section).and_then(|s| s.get(k.name));
            if k.dotted() == SEED {
                if self.inner.surface.seed != Params::paper_baseline().surface.seed {
                    dict.set_item(SEED, self.inner.surface.seed)?;
                }
            } else if a != b {
                dict.set_item(k.dotted(), b.map(|v| to_py(py, v)).transpose()?)?;
            }
        }
        Ok(dict)
    }

    /// A copy.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    fn __contains__(&self, key: &str) -> bool {
        get_value(&self.inner, key).is_ok()
    }

    fn __len__(&self) -> usize {
        config::keys().len()
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        PyList::new(py, Self::keys())?
            .try_iter()
            .map(Bound::into_any)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let changes = self.changes(py)?;
        if changes.is_empty() {
            Ok("hdi.Params()".to_owned())
        } else {
            Ok(format!("hdi.Params({})", changes.repr()?))
        }
    }

    /// Pickling: the class and the parameters as JSON.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let json = serde_json::to_string(&slf.borrow().inner)
            .map_err(|e| err(Kind::Config, e.to_string()))?;
        PyTuple::new(
            py,
            [
                slf.get_type().into_any(),
                PyTuple::empty(py).into_any(),
                PyString::new(py, &json).into_any(),
            ],
        )
    }

    /// Unpickling: the parameters from their JSON (as `summary.json` holds them),
    /// validated.
    fn __setstate__(&mut self, state: &str) -> PyResult<()> {
        let inner: Params =
            serde_json::from_str(state).map_err(|e| err(Kind::Config, e.to_string()))?;
        inner
            .validate()
            .map_err(|e| err(Kind::Config, e.to_string()))?;
        self.inner = inner;
        Ok(())
    }
}

/// The `KEY=VALUE` arguments of the command line's `--set` for a mapping of dotted keys
/// to Python values (as `Params.set` converts them).
#[pyfunction]
pub fn set_args(mapping: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    let mut out = Vec::new();
    for (key, obj) in items_of(mapping, None)? {
        match from_py(&key, &obj)? {
            Some(v) => out.push(format!("{}={}", key.trim(), format_value(&v))),
            None => {
                return Err(PyTypeError::new_err(format!(
                    "{key}: None (unset) cannot be given as a --set value"
                )));
            }
        }
    }
    Ok(out)
}
