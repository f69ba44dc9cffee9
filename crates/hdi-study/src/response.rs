//! The two responses of the regression (model.md §11).

use std::fmt;

/// A response `y_k` of the paper's regression (paper §VII).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum Response {
    /// y1: maximum bouncing height of pad 1, z1max = max_t g_1(t) \[m\].
    Z1max,
    /// y2: maximum contact pressure of pad 1 \[Pa\].
    ContactPressure,
}

impl Response {
    /// Both responses, in the paper's order `k = 1, 2`.
    pub const ALL: [Response; 2] = [Response::Z1max, Response::ContactPressure];

    /// The stable name (`z1max`, `max_contact_pressure`), as in `runs.csv`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Response::Z1max => "z1max",
            Response::ContactPressure => "max_contact_pressure",
        }
    }

    /// The response named `name` ([`Response::name`]), if it is one of the paper's.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Response> {
        Response::ALL.into_iter().find(|r| r.name() == name)
    }

    /// The paper's words for it (Table I).
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Response::Z1max => "Maximum bouncing height",
            Response::ContactPressure => "Maximum contact pressure",
        }
    }

    /// The SI unit: `m`, `Pa`.
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Response::Z1max => "m",
            Response::ContactPressure => "Pa",
        }
    }

    /// The paper's multiple correlation coefficient R of its fit (paper §VII:
    /// 0.94 and 0.97).
    #[must_use]
    pub fn paper_correlation(self) -> f64 {
        match self {
            Response::Z1max => 0.94,
            Response::ContactPressure => 0.97,
        }
    }
}

impl fmt::Display for Response {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
