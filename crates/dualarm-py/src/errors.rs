//! Errors as Python exceptions: a scenario that cannot be read, set or built
//! raises [`ScenarioError`], a `ValueError` subclass carrying the command
//! line's message (the key, the value and what was expected).

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    dualarm,
    ScenarioError,
    PyValueError,
    "A scenario key, value or file was refused: the message is the command line's (it names the key, the value and what was expected)."
);

create_exception!(
    dualarm,
    SimulationError,
    pyo3::exceptions::PyRuntimeError,
    "A simulation failed numerically (an arm out of reach, a singular Jacobian): the message says when and why."
);

/// A scenario error with `message`.
pub fn scenario_error(message: impl ToString) -> PyErr {
    ScenarioError::new_err(message.to_string())
}

/// A simulation error with `message`.
pub fn simulation_error(message: impl ToString) -> PyErr {
    SimulationError::new_err(message.to_string())
}

/// A study's error as the Python exception a user expects: a scenario or
/// argument refused is a ScenarioError (its message the command line's), a
/// folder or file that cannot be written an OSError, a report that cannot be
/// made an OSError naming the file.
pub fn study_error(e: dualarm_study::StudyError) -> PyErr {
    match e {
        dualarm_study::StudyError::Config(e) => scenario_error(e),
        dualarm_study::StudyError::Output(e) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        dualarm_study::StudyError::Report(e) => pyo3::exceptions::PyOSError::new_err(e.to_string()),
    }
}

/// A ValueError with `message` (a value the user gave, named with what was expected).
pub fn value_error(message: impl ToString) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(message.to_string())
}
