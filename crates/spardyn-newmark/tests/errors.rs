//! Every failure is a clear error naming the time, the DOF or the field; the state stays clean.

use nalgebra::{Matrix1, Matrix2, SMatrix, SVector, Vector1, Vector2};
use spardyn_newmark::test_models::{NonlinearOscillator, duffing_oscillator, free_oscillator};
use spardyn_newmark::{
    IterationScheme, Load, Newmark, NewmarkConfig, NewmarkError, StructuralSystem,
};

/// Wraps a system and adds a constant `force` to its load from `onset` (s) on.
#[derive(Clone, Debug)]
struct Switched<const N: usize> {
    inner: NonlinearOscillator<N>,
    onset: f64,
    force: SVector<f64, N>,
    /// `Err` instead of a load from `failure` (s) on.
    failure: f64,
}

#[derive(Debug, thiserror::Error)]
#[error("line {line} cannot be solved")]
struct LineError {
    line: usize,
}

impl<const N: usize> StructuralSystem<N> for Switched<N> {
    type Error = LineError;

    fn mass(&self) -> &SMatrix<f64, N, N> {
        &self.inner.mass
    }

    fn damping(&self) -> &SMatrix<f64, N, N> {
        &self.inner.damping
    }

    fn load(
        &mut self,
        time: f64,
        displacement: &SVector<f64, N>,
        velocity: &SVector<f64, N>,
    ) -> Result<Load<N>, LineError> {
        if time >= self.failure {
            return Err(LineError { line: 3 });
        }
        let mut load = self.inner.load(time, displacement, velocity).unwrap();
        if time >= self.onset {
            load.force += self.force;
        }
        Ok(load)
    }
}

/// Two uncoupled unit oscillators at rest; a force `force` from `onset` on.
fn switched(onset: f64, force: Vector2<f64>) -> Switched<2> {
    Switched {
        inner: NonlinearOscillator {
            mass: Matrix2::identity(),
            damping: Matrix2::zeros(),
            stiffness: Matrix2::identity(),
            cubic_stiffness: Vector2::new(0.0, 3.0),
            quadratic_damping: Vector2::zeros(),
            force_amplitude: Vector2::zeros(),
            force_frequency: 0.0,
        },
        onset,
        force,
        failure: f64::INFINITY,
    }
}

fn start<S: StructuralSystem<2>>(
    system: S,
    config: NewmarkConfig<2>,
) -> Result<Newmark<S, 2>, NewmarkError<S::Error>> {
    Newmark::new(system, config, 0.0, Vector2::zeros(), Vector2::zeros())
}

fn config(time_step: f64) -> NewmarkConfig<2> {
    NewmarkConfig {
        time_step,
        ..NewmarkConfig::default()
    }
}

#[test]
fn bad_configs_name_the_field_and_value() {
    let good = config(0.1);
    let cases: [(NewmarkConfig<2>, &str, f64); 9] = [
        (
            NewmarkConfig {
                time_step: 0.0,
                ..good
            },
            "time_step",
            0.0,
        ),
        (
            NewmarkConfig {
                time_step: f64::INFINITY,
                ..good
            },
            "time_step",
            f64::INFINITY,
        ),
        (
            NewmarkConfig {
                beta: -0.25,
                ..good
            },
            "beta",
            -0.25,
        ),
        (NewmarkConfig { beta: 0.0, ..good }, "beta", 0.0),
        (
            NewmarkConfig {
                gamma: f64::NEG_INFINITY,
                ..good
            },
            "gamma",
            f64::NEG_INFINITY,
        ),
        (
            NewmarkConfig {
                tolerance: 0.0,
                ..good
            },
            "tolerance",
            0.0,
        ),
        (
            NewmarkConfig {
                tangent_interval: 0,
                ..good
            },
            "tangent_interval",
            0.0,
        ),
        (
            NewmarkConfig {
                maximum_iterations: 0,
                ..good
            },
            "maximum_iterations",
            0.0,
        ),
        (
            NewmarkConfig {
                displacement_scale: Vector2::new(1e-6, -1.0),
                ..good
            },
            "displacement_scale",
            -1.0,
        ),
    ];
    for (bad, name, number) in cases {
        match start(switched(0.0, Vector2::zeros()), bad) {
            Err(NewmarkError::InvalidConfig { field, value }) => {
                assert_eq!((field, value), (name, number));
            }
            other => panic!("{name}: {other:?}"),
        }
    }
    // NaN is not equal to itself: checked apart.
    let nan = NewmarkConfig {
        tolerance: f64::NAN,
        ..good
    };
    assert!(matches!(
        start(switched(0.0, Vector2::zeros()), nan),
        Err(NewmarkError::InvalidConfig { field: "tolerance", value }) if value.is_nan()
    ));
    let message = start(
        switched(0.0, Vector2::zeros()),
        NewmarkConfig { beta: 0.0, ..good },
    )
    .unwrap_err()
    .to_string();
    assert_eq!(
        message,
        "invalid Newmark input: beta = 0 (must be positive and finite)"
    );
    let (problem, _) = free_oscillator();
    let error = Newmark::new(
        problem.system,
        NewmarkConfig::default(),
        f64::NAN,
        Vector1::zeros(),
        Vector1::zeros(),
    )
    .unwrap_err();
    assert!(
        matches!(error, NewmarkError::InvalidConfig { field: "time", .. }),
        "{error:?}"
    );
}

#[test]
fn a_strong_nonlinearity_with_few_iterations_does_not_converge() {
    // k3 = 1e6 N/m^3 released from 1 m with dt = 0.1 s: the predictor x + dt^2/2 a lands at
    // -5000 m and Newton on the cubic only gains a factor 3/2 per iteration from there.
    let (mut problem, _) = duffing_oscillator();
    problem.system.cubic_stiffness[0] = 1e6;
    let config = NewmarkConfig {
        time_step: 0.1,
        maximum_iterations: 5,
        ..NewmarkConfig::default()
    };
    let mut solver = problem.clone().integrator(config).unwrap();
    let before = *solver.state();
    match solver.step() {
        Err(NewmarkError::NotConverged {
            time,
            dof,
            residual,
            iterations,
        }) => {
            assert_eq!((time, dof, iterations), (0.1, 0, 5));
            assert!(residual > 1e-4 && residual.is_finite(), "{residual}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        *solver.state(),
        before,
        "a failed step leaves the state alone"
    );
    // The default 30 iterations are enough.
    let mut solver = problem
        .integrator(NewmarkConfig {
            time_step: 0.1,
            ..NewmarkConfig::default()
        })
        .unwrap();
    let info = solver.step().unwrap();
    assert!(info.iterations > 5, "{info:?}");
}

#[test]
fn not_converged_reports_the_failing_step_and_dof() {
    // At rest nothing moves and one iteration confirms it; from t = 0.55 s a force on DOF 1
    // (the nonlinear one) needs more than the single iteration allowed.
    let config = NewmarkConfig {
        maximum_iterations: 1,
        ..config(0.1)
    };
    let mut solver = start(switched(0.55, Vector2::new(0.0, 2.0)), config).unwrap();
    for _ in 0..5 {
        assert_eq!(solver.step().unwrap().iterations, 1);
    }
    match solver.step() {
        Err(NewmarkError::NotConverged {
            time,
            dof,
            iterations,
            ..
        }) => {
            assert!((time - 0.6).abs() < 1e-12, "{time}");
            assert_eq!((dof, iterations), (1, 1));
        }
        other => panic!("{other:?}"),
    }
    assert!((solver.state().time - 0.5).abs() < 1e-12);
}

/// A 2-DOF system whose load turns non-finite from `onset` on.
#[derive(Debug)]
struct Poisoned {
    mass: Matrix2<f64>,
    onset: f64,
    poison: Poison,
}

/// Where [`Poisoned`]'s load turns non-finite, and to what.
#[derive(Clone, Copy, Debug)]
enum Poison {
    /// The force of DOF 1.
    Force(f64),
    /// The tangent stiffness's entry `(row, column)`.
    Stiffness(usize, usize, f64),
}

impl Poison {
    /// The DOF an error should name: the force's, or the entry's row.
    fn dof(self) -> usize {
        match self {
            Self::Force(_) => 1,
            Self::Stiffness(row, _, _) => row,
        }
    }
}

impl StructuralSystem<2> for Poisoned {
    type Error = std::convert::Infallible;

    fn mass(&self) -> &Matrix2<f64> {
        &self.mass
    }

    fn damping(&self) -> &Matrix2<f64> {
        &self.mass
    }

    fn load(
        &mut self,
        time: f64,
        displacement: &Vector2<f64>,
        _velocity: &Vector2<f64>,
    ) -> Result<Load<2>, Self::Error> {
        let mut load = Load {
            force: Vector2::new(1.0, 0.0) - displacement,
            stiffness: Matrix2::identity(),
            damping: None,
        };
        if time >= self.onset {
            match self.poison {
                Poison::Force(value) => load.force[1] = value,
                Poison::Stiffness(row, column, value) => load.stiffness[(row, column)] = value,
            }
        }
        Ok(load)
    }
}

#[test]
fn non_finite_loads_are_reported_with_time_and_dof() {
    // Every entry of the tangent, NaN and either infinity: the load is searched only once the
    // solve has gone wrong, so each must spoil the solve.
    let mut poisons = vec![Poison::Force(f64::NAN), Poison::Force(f64::INFINITY)];
    for (row, column) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            poisons.push(Poison::Stiffness(row, column, value));
        }
    }
    for poison in poisons {
        let system = Poisoned {
            mass: Matrix2::identity(),
            onset: 0.25,
            poison,
        };
        let mut solver = start(system, config(0.1)).unwrap();
        solver.step().unwrap();
        solver.step().unwrap();
        let clean = *solver.state();
        match solver.step() {
            Err(NewmarkError::NonFinite { time, dof }) => {
                assert!((time - 0.3).abs() < 1e-12, "{poison:?}: {time}");
                assert_eq!(dof, poison.dof(), "{poison:?}");
            }
            other => panic!("{poison:?}: {other:?}"),
        }
        assert_eq!(*solver.state(), clean);
        assert!(
            clean
                .displacement
                .iter()
                .chain(&clean.velocity)
                .chain(&clean.acceleration)
                .all(|v| v.is_finite())
        );
    }
    // The paper's scheme solves with the matrix frozen at the start: a later tangent, which it
    // never reads, cannot spoil a step, and a force still can.
    let paper = NewmarkConfig {
        iteration: IterationScheme::Paper,
        ..config(0.1)
    };
    for poison in [Poison::Stiffness(1, 0, f64::NAN), Poison::Force(f64::NAN)] {
        let system = Poisoned {
            mass: Matrix2::identity(),
            onset: 0.25,
            poison,
        };
        let mut solver = start(system, paper).unwrap();
        let steps: Result<Vec<_>, _> = (0..5).map(|_| solver.step()).collect();
        match (poison, steps) {
            (Poison::Stiffness(..), Ok(_)) => {
                let state = solver.state();
                assert!(state.displacement.iter().all(|v| v.is_finite()));
            }
            (Poison::Force(_), Err(NewmarkError::NonFinite { dof: 1, .. })) => {}
            (poison, other) => panic!("{poison:?}: {other:?}"),
        }
    }
    // A kept tangent: the first iteration of a step evaluates the force alone, whose
    // non-finite entry is named as well.
    let kept = NewmarkConfig {
        tangent_interval: 10,
        ..config(0.1)
    };
    for poison in [Poison::Force(f64::NAN), Poison::Force(f64::NEG_INFINITY)] {
        let system = Poisoned {
            mass: Matrix2::identity(),
            onset: 0.25,
            poison,
        };
        let mut solver = start(system, kept).unwrap();
        solver.step().unwrap();
        assert_eq!(
            solver.step().unwrap().tangents,
            1,
            "the second step's second iteration"
        );
        let clean = *solver.state();
        match solver.step() {
            Err(NewmarkError::NonFinite { time, dof: 1 }) => assert!((time - 0.3).abs() < 1e-12),
            other => panic!("{poison:?}: {other:?}"),
        }
        assert_eq!(*solver.state(), clean);
    }
    // At the initial state, and in the initial state itself.
    let system = Poisoned {
        mass: Matrix2::identity(),
        onset: 0.0,
        poison: Poison::Force(f64::NAN),
    };
    assert!(matches!(
        start(system, config(0.1)),
        Err(NewmarkError::NonFinite { time: 0.0, dof: 1 })
    ));
    let system = Poisoned {
        mass: Matrix2::identity(),
        onset: 1.0,
        poison: Poison::Force(f64::NAN),
    };
    let error = Newmark::new(
        system,
        config(0.1),
        2.0,
        Vector2::new(0.0, f64::NAN),
        Vector2::zeros(),
    )
    .unwrap_err();
    assert!(
        matches!(error, NewmarkError::NonFinite { time: 2.0, dof: 1 }),
        "{error:?}"
    );
}

#[test]
fn singular_matrices_are_reported() {
    let system = Poisoned {
        mass: Matrix2::new(1.0, 1.0, 1.0, 1.0),
        onset: 1.0,
        poison: Poison::Force(f64::NAN),
    };
    assert!(matches!(
        start(system, config(0.1)),
        Err(NewmarkError::SingularMass { time: 0.0 })
    ));

    // A negative spring -400 N/m cancels a0 m = 4 / dt^2 with m = 1 kg and dt = 0.1 s.
    let mut problem = free_oscillator().0;
    problem.system.mass = Matrix1::new(1.0);
    problem.system.stiffness = Matrix1::new(-400.0);
    problem.displacement = Vector1::new(0.1);
    let mut solver = problem
        .clone()
        .integrator(NewmarkConfig {
            time_step: 0.1,
            ..NewmarkConfig::default()
        })
        .unwrap();
    assert!(
        matches!(solver.step(), Err(NewmarkError::SingularEffectiveStiffness { time }) if (time - 0.1).abs() < 1e-12)
    );
    let paper = NewmarkConfig {
        time_step: 0.1,
        iteration: IterationScheme::Paper,
        ..NewmarkConfig::default()
    };
    assert!(matches!(
        problem.integrator(paper),
        Err(NewmarkError::SingularEffectiveStiffness { time: 0.0 })
    ));
}

#[test]
fn system_errors_are_passed_on() {
    let mut system = switched(0.0, Vector2::zeros());
    system.failure = 0.15;
    let mut solver = start(system, config(0.1)).unwrap();
    solver.step().unwrap();
    let error = solver.step().unwrap_err();
    assert!(
        matches!(error, NewmarkError::System(LineError { line: 3 })),
        "{error:?}"
    );
    assert_eq!(
        error.to_string(),
        "structural system failed: line 3 cannot be solved"
    );
    assert!((solver.into_system().onset - 0.0).abs() < f64::EPSILON);
}
