//! The shared-budget flags `harness run` and `harness replay` take: each overrides the same key
//! of an experiment's `[budget]`.

use results::Limits;

/// `--budget-*`: the limits every planner shares.
#[derive(clap::Args, Debug, Default)]
pub(super) struct BudgetArgs {
    /// Shared budget: CPU milliseconds of `plan` per trial (machine-dependent).
    #[arg(long, value_name = "MS")]
    budget_time_ms: Option<f64>,
    /// Shared budget: collision checks per trial.
    #[arg(long, value_name = "N")]
    budget_collision_checks: Option<u64>,
    /// Shared budget: samples per trial.
    #[arg(long, value_name = "N")]
    budget_samples: Option<u64>,
    /// Shared budget: iterations per trial.
    #[arg(long, value_name = "N")]
    budget_iterations: Option<u64>,
}

impl BudgetArgs {
    /// Whether any flag is given.
    pub(super) fn any(&self) -> bool {
        self.budget_time_ms.is_some()
            || self.budget_collision_checks.is_some()
            || self.budget_samples.is_some()
            || self.budget_iterations.is_some()
    }

    /// `over` with each limit given on the command line in its place, checked.
    pub(super) fn over(&self, over: Limits) -> Result<Limits, String> {
        let limits = Limits {
            time_ms: self.budget_time_ms.or(over.time_ms),
            collision_checks: self.budget_collision_checks.or(over.collision_checks),
            samples: self.budget_samples.or(over.samples),
            iterations: self.budget_iterations.or(over.iterations),
        };
        limits
            .check()
            .map(|()| limits)
            .map_err(|e| format!("--budget: {e}"))
    }
}
