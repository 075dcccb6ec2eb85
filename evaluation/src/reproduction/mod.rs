//! The study's estimation grid flown with the estimator's thesis mode and counted as the
//! study counts (Kantue 2011, section 4.6, Tables 4.2-4.56): per derivative, the number of
//! 20 ms steps at which the published estimate is within 5% ("95% confidence") and within
//! 40% ("60% confidence") of the reference, for stacks (windows) of 50, 100 and 150 samples,
//! the DM and the MDM, in the ideal and the turbulence case, at 0, 10 and 20 m/s.
//!
//! Each derivative is counted on the flight of the control that excites it, as appendix C
//! flies them (one 3211 per control; [`crate::estimation::FLIGHTS`]), over every step of the
//! flight, the window starting full of trim samples (the flight's first, the signals being
//! absolute): appendix C loops over every time step
//! from the first (`for cd = 1:counter`), each a full-width window row of the simulation's
//! buffer, so the study's window was padded from t = 0 and its estimates scored from there.
//! The study's own hover counts (Tables
//! 4.2-4.19) are carried in `evaluation/data/thesis_hover_counts.csv` beside ours. Each
//! derivative's series is read by name, or, as a hypothesis, through appendix C's row
//! bookkeeping ([`rows`]).

pub mod rows;

use fmu_estimator::signals::{DERIVATIVES, derivative};
use fmu_estimator::{Config, Method, Mode};

use crate::EvalError;
use crate::estimation::{
    Air, Case, FLIGHTS, FlightData, FlightPlan, NEGLIGIBLE_REFERENCE, SPEEDS, STEP, Setting,
    WINDOWS, method_name, replay, simulate_planned,
};

/// Within this fraction of the reference: the study's "95% confidence".
pub const HIGH: f64 = 0.05;
/// Within this fraction: the study's "60% confidence".
pub const LOW: f64 = 0.40;

/// The flights of the grid: one per control, the heading-lock gyro on (the flight the study
/// flew; [`FLIGHTS`] adds the pedal flight with the gyro off as a diagnostic).
pub const GRID_FLIGHTS: [&str; 5] = ["lon", "lat", "col", "ped", "thr"];

/// One cell of the tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Count {
    /// Trim speed (m/s).
    pub speed: f64,
    /// The estimator's name of the derivative.
    pub derivative: &'static str,
    /// Ideal or turbulence.
    pub case: Case,
    /// DM or MDM.
    pub method: Method,
    /// Window (samples).
    pub stack: usize,
    /// Steps within [`HIGH`] of the reference.
    pub within_95: usize,
    /// Steps within [`LOW`].
    pub within_60: usize,
    /// Steps counted (every step of the flight; from the first full window without padding).
    pub scored: usize,
    /// The reference (SI).
    pub reference: f64,
}

/// The study's hover count of one cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyCount {
    /// Table number in the thesis.
    pub table: &'static str,
    /// Within 95%.
    pub within_95: usize,
    /// Within 60%.
    pub within_60: usize,
}

/// The study's hover tables, as carried in `evaluation/data/thesis_hover_counts.csv`.
const STUDY_HOVER: &str = include_str!("../../data/thesis_hover_counts.csv");

/// The study's hover count for a cell, if the study gives one.
pub fn study_hover(
    derivative: &str,
    case: Case,
    method: Method,
    stack: usize,
) -> Option<StudyCount> {
    STUDY_HOVER.lines().skip(1).find_map(|line| {
        let f: Vec<&str> = line.split(',').collect();
        let [table, name, c, m, s, high, low] = f[..] else {
            return None;
        };
        let matches = name == derivative
            && c == case.name()
            && m == method_name(method)
            && s.parse() == Ok(stack);
        matches.then(|| StudyCount {
            table,
            within_95: high.parse().unwrap_or(0),
            within_60: low.parse().unwrap_or(0),
        })
    })
}

/// The part of the grid to fly.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Indices into [`SPEEDS`].
    pub speeds: Vec<usize>,
    /// Cases.
    pub cases: Vec<Case>,
    /// Methods.
    pub methods: Vec<Method>,
    /// Windows.
    pub stacks: Vec<usize>,
    /// newrb's spread, if not the thesis's (a hypothesis to measure, not the study's setting).
    pub spread: Option<f64>,
    /// newrb's MSE goal, if not the thesis's (likewise).
    pub goal: Option<f64>,
    /// The OLS collinearity floor, if not the thesis mode's (likewise).
    pub collinearity: Option<f64>,
    /// Feed the networks the commanded deltas instead of the servo models' deflections
    /// (likewise).
    pub commands: bool,
    /// Train the thesis mode's DM networks on absolute values, as thesis 4.5.3 describes the
    /// DM, instead of the sample differences appendix C prepares for both methods (likewise).
    pub dm_on_absolute_values: bool,
    /// How the flights are flown: the 3211's start and unit, the length, the noisy air.
    pub plan: FlightPlan,
    /// Start the window full of trim samples (the flight's first) and score from the first
    /// step, as appendix C does; without, score from the first full window (a hypothesis).
    pub padded: bool,
    /// Pad with zeros (a Simulink Buffer block's default initial condition) instead of the
    /// flight's first sample, the trim state: the sensed signals are absolute, so zeros put
    /// a step of the trim attitude and flapping (5.1 deg of roll at hover) into the first
    /// windows (a hypothesis).
    pub pad_with_zeros: bool,
    /// Count the FMU's shipped default (its settings, the grid's window and method) instead
    /// of the thesis mode: what goes beyond the study, counted the study's way.
    pub shipped: bool,
    /// Read each derivative's series through appendix C's row bookkeeping ([`rows`])
    /// instead of by name (a hypothesis).
    pub appendix_c_rows: bool,
    /// References scored against instead of the plant's, by derivative index, at every
    /// speed flown (a hypothesis: how far a count moves with the reference the study may
    /// have used).
    pub references: Vec<(usize, f64)>,
}

impl Grid {
    /// The study's whole grid.
    pub fn full() -> Self {
        Self {
            speeds: (0..SPEEDS.len()).collect(),
            cases: vec![Case::Ideal, Case::Noisy],
            methods: vec![Method::Delta, Method::ModifiedDelta],
            stacks: WINDOWS.to_vec(),
            spread: None,
            goal: None,
            collinearity: None,
            commands: false,
            dm_on_absolute_values: false,
            plan: FlightPlan::EVALUATION,
            padded: true,
            pad_with_zeros: false,
            shipped: false,
            appendix_c_rows: false,
            references: Vec::new(),
        }
    }

    /// Keeps only the given speeds (m/s), case, method and stacks (each if given); an
    /// unknown value is an error that names the known ones.
    pub fn narrow(
        &mut self,
        speeds: &[f64],
        case: Option<&str>,
        method: Option<&str>,
        stacks: &[usize],
    ) -> Result<(), EvalError> {
        let unknown = |what: &str, value: String, known: &str| {
            EvalError::Model(format!("unknown {what} {value}: the grid has {known}"))
        };
        if !speeds.is_empty() {
            self.speeds = speeds
                .iter()
                .map(|v| {
                    SPEEDS
                        .iter()
                        .position(|s| s == v)
                        .ok_or_else(|| unknown("speed", v.to_string(), "0, 10 and 20 m/s"))
                })
                .collect::<Result<_, _>>()?;
        }
        if let Some(c) = case {
            self.cases = vec![match c {
                "ideal" => Case::Ideal,
                "noisy" => Case::Noisy,
                _ => return Err(unknown("case", c.into(), "ideal and noisy")),
            }];
        }
        if let Some(m) = method {
            self.methods = vec![match m {
                "DM" => Method::Delta,
                "MDM" => Method::ModifiedDelta,
                _ => return Err(unknown("method", m.into(), "DM and MDM")),
            }];
        }
        if !stacks.is_empty() {
            if let Some(s) = stacks.iter().find(|s| !WINDOWS.contains(s)) {
                return Err(unknown("stack", s.to_string(), "50, 100 and 150"));
            }
            self.stacks = stacks.to_vec();
        }
        Ok(())
    }

    /// Times the 3211 from `start` (s) with unit `unit` (s) in a flight of `length` (s), each
    /// the evaluation's if not given; a flight shorter than the multistep or the largest
    /// stack, or a negative or non-finite time, is an error.
    pub fn retime(
        &mut self,
        start: Option<f64>,
        unit: Option<f64>,
        length: Option<f64>,
    ) -> Result<(), EvalError> {
        let start = start.unwrap_or(self.plan.start);
        let unit = unit.unwrap_or(self.plan.unit);
        let length = length.unwrap_or(self.plan.steps as f64 * STEP);
        let largest_stack = self.stacks.iter().copied().max().unwrap_or(0) as f64 * STEP;
        let shortest = (start + 7.0 * unit).max(largest_stack);
        let in_range = start.is_finite()
            && start >= 0.0
            && unit.is_finite()
            && unit > 0.0
            && length.is_finite()
            && length > shortest;
        if !in_range {
            return Err(EvalError::Model(format!(
                "a 3211 from {start} s with a {unit} s unit in a {length} s flight: the start \
                 must be at least 0, the unit above 0 and the flight longer than {shortest} s \
                 (the multistep and the largest stack)"
            )));
        }
        self.plan = FlightPlan {
            start,
            unit,
            steps: (length / STEP).round() as usize,
            ..self.plan
        };
        Ok(())
    }

    /// The noisy case's turbulence W20 (m/s) and sensor noise (fraction), each the
    /// evaluation's if not given; a negative, non-finite or (noise) over-1 value is an error.
    pub fn set_air(&mut self, w20: Option<f64>, noise: Option<f64>) -> Result<(), EvalError> {
        let w20 = w20.unwrap_or(self.plan.noisy.turbulence_w20);
        let noise = noise.unwrap_or(self.plan.noisy.sensor_noise);
        if !(w20.is_finite() && w20 >= 0.0 && (0.0..=1.0).contains(&noise)) {
            return Err(EvalError::Model(format!(
                "turbulence W20 {w20} m/s and sensor noise {noise}: W20 must be at least 0 \
                 and finite, the noise between 0 and 1"
            )));
        }
        self.plan.noisy = Air {
            turbulence_w20: w20,
            sensor_noise: noise,
        };
        Ok(())
    }

    /// The noisy case's additive sensor noise as a multiple of the plant's (1 if not given);
    /// a negative or non-finite value is an error.
    pub fn set_additive_noise(&mut self, share: Option<f64>) -> Result<(), EvalError> {
        let share = share.unwrap_or(1.0);
        if !(share.is_finite() && share >= 0.0) {
            return Err(EvalError::Model(format!(
                "additive noise {share}: a multiple of the plant's, at least 0 and finite"
            )));
        }
        self.plan.additive_noise = share;
        Ok(())
    }

    /// Scores each `NAME=VALUE` derivative against VALUE (SI) instead of the plant's
    /// reference; an unknown name, a malformed pair or a zero or non-finite value is an
    /// error.
    pub fn set_references(&mut self, pairs: &[String]) -> Result<(), EvalError> {
        let mut references = Vec::with_capacity(pairs.len());
        for pair in pairs {
            let bad = |why: &str| {
                EvalError::Model(format!(
                    "reference {pair:?}: {why} (NAME=VALUE, NAME one of {})",
                    DERIVATIVES.map(|d| d.name).join(", ")
                ))
            };
            let (name, value) = pair.split_once('=').ok_or_else(|| bad("no '='"))?;
            let k = derivative(name.trim()).ok_or_else(|| bad("unknown derivative"))?;
            let value: f64 = value.trim().parse().map_err(|_| bad("not a number"))?;
            if !(value.is_finite() && value != 0.0) {
                return Err(bad("the value must be finite and not zero"));
            }
            references.push((k, value));
        }
        self.references = references;
        Ok(())
    }
}

/// The estimator's configuration for `setting` with the grid's hypotheses applied.
fn configure(setting: &Setting, grid: &Grid) -> Result<Config, EvalError> {
    let mut config = if grid.shipped {
        Config {
            window: setting.window,
            method: setting.method,
            ..fmu_estimator::fmu::default_config().map_err(EvalError::Model)?
        }
    } else {
        setting.config()
    };
    if let Some(s) = grid.spread {
        config.spread = s;
    }
    if let Some(g) = grid.goal {
        config.goal = g;
    }
    config.variant.servo_model &= !grid.commands;
    if let Some(c) = grid.collinearity {
        config.variant.collinearity = c;
    }
    config.variant.dm_on_differences &= !grid.dm_on_absolute_values;
    Ok(config)
}

/// The flight as replayed (led by a window less one of its first sample, the trim state, or
/// of zeros, when the grid pads) and the index of its first scored step.
fn as_replayed(data: &FlightData, window: usize, grid: &Grid) -> (FlightData, usize) {
    let pad = window - 1;
    if !grid.padded {
        return (data.clone(), pad);
    }
    let lead = match data.samples.first() {
        Some(&first) if !grid.pad_with_zeros => first,
        _ => Default::default(),
    };
    let mut padded = data.clone();
    padded.samples.splice(0..0, std::iter::repeat_n(lead, pad));
    (padded, pad)
}

/// The cell of derivative `k` from its scored `series`, or None for a negligible
/// reference.
fn count(
    k: usize,
    series: &[f64],
    data: &FlightData,
    speed: f64,
    case: Case,
    setting: &Setting,
) -> Option<Count> {
    let reference = data.references[k];
    if reference.abs() < NEGLIGIBLE_REFERENCE {
        return None;
    }
    let within = |limit: f64| {
        series
            .iter()
            .filter(|&&v| (v - reference).abs() <= limit * reference.abs())
            .count()
    };
    Some(Count {
        speed,
        derivative: DERIVATIVES[k].name,
        case,
        method: setting.method,
        stack: setting.window,
        within_95: within(HIGH),
        within_60: within(LOW),
        scored: series.len(),
        reference,
    })
}

/// Counts one replay of `data` at `setting`, each derivative read by name.
fn count_flight(
    data: &FlightData,
    speed: f64,
    case: Case,
    derivatives: &[&'static str],
    setting: &Setting,
    grid: &Grid,
) -> Result<Vec<Count>, EvalError> {
    let config = configure(setting, grid)?;
    let (replayed, first) = as_replayed(data, setting.window, grid);
    let series = replay(&replayed, &config)?;
    let scored = &series[first.min(series.len())..];
    Ok(derivatives
        .iter()
        .filter_map(|name| {
            let k = derivative(name)?;
            let values: Vec<f64> = scored.iter().map(|o| o[k].value).collect();
            count(k, &values, data, speed, case, setting)
        })
        .collect())
}

/// Flies `grid` with the thesis mode (or the shipped default) and counts every cell, in grid
/// order (speed, case, flight, method, stack).
pub fn fly(grid: &Grid) -> Result<Vec<Count>, EvalError> {
    let mut jobs = Vec::new();
    for &s in &grid.speeds {
        for &case in &grid.cases {
            for name in GRID_FLIGHTS {
                let f = FLIGHTS
                    .iter()
                    .position(|f| f.name == name)
                    .ok_or_else(|| EvalError::Model(format!("no flight {name}")))?;
                jobs.push((s, case, f));
            }
        }
    }
    if grid.appendix_c_rows {
        return fly_rows(grid, &jobs);
    }
    let settings = settings(grid);
    let flown = crate::parallel::map(&jobs, |&(s, case, f)| -> Result<Vec<Count>, EvalError> {
        let data = simulate_scored(s, case, f, grid)?;
        let mut counts = Vec::new();
        for setting in &settings {
            counts.extend(count_flight(
                &data,
                SPEEDS[s],
                case,
                FLIGHTS[f].derivatives,
                setting,
                grid,
            )?);
        }
        Ok(counts)
    });
    let mut all = Vec::new();
    for counts in flown {
        all.extend(counts?);
    }
    Ok(all)
}

/// Flies flight `f` at speed index `s` in `case` as `grid` plans it, with the grid's
/// references in place of the plant's where it gives them.
fn simulate_scored(s: usize, case: Case, f: usize, grid: &Grid) -> Result<FlightData, EvalError> {
    let mut data = simulate_planned(s, case, f, grid.plan)?;
    for &(k, value) in &grid.references {
        data.references[k] = value;
    }
    Ok(data)
}

/// The grid's settings in its order (method, then stack).
fn settings(grid: &Grid) -> Vec<Setting> {
    let mut settings = Vec::new();
    for &method in &grid.methods {
        for &window in &grid.stacks {
            settings.push(Setting {
                mode: Mode::Thesis,
                method,
                window,
            });
        }
    }
    settings
}

/// The grid counted through appendix C's row bookkeeping ([`rows`]): the flights replayed
/// in parallel, then booked per speed, case and setting over the flights in appendix C's
/// order; cells in grid order. `jobs` are (speed index, case, flight index), the flights of
/// one speed and case consecutive in [`GRID_FLIGHTS`] order.
fn fly_rows(grid: &Grid, jobs: &[(usize, Case, usize)]) -> Result<Vec<Count>, EvalError> {
    let settings = settings(grid);
    let traced = crate::parallel::map(jobs, |&(s, case, f)| {
        let data = simulate_scored(s, case, f, grid)?;
        let channels = rows::traced_channels(FLIGHTS[f].name, SPEEDS[s]);
        let traces = settings
            .iter()
            .map(|setting| {
                let config = configure(setting, grid)?;
                let (replayed, first) = as_replayed(&data, setting.window, grid);
                let mut trace = rows::trace(&replayed, &config, &channels)?;
                trace.drain(..first.min(trace.len()));
                Ok(trace)
            })
            .collect::<Result<Vec<_>, EvalError>>()?;
        Ok::<_, EvalError>((data, traces))
    });
    let traced: Vec<_> = traced.into_iter().collect::<Result<_, _>>()?;
    let mut keyed = Vec::new();
    let flown: Vec<_> = jobs.iter().zip(&traced).collect();
    for (run, flights) in flown.chunks(GRID_FLIGHTS.len()).enumerate() {
        for (si, setting) in settings.iter().enumerate() {
            let steps = flights.first().map_or(0, |(_, (_, t))| t[si].len());
            let mut ledger = rows::Ledger::new(steps);
            for (fi, ((s, case, f), (data, traces))) in flights.iter().enumerate() {
                let flight = FLIGHTS[*f];
                for plotted in rows::plotted(flight.name, SPEEDS[*s]) {
                    for read in ledger.run(&traces[si], plotted) {
                        let name = DERIVATIVES[read.derivative].name;
                        if !flight.derivatives.contains(&name) {
                            continue;
                        }
                        let cell = count(
                            read.derivative,
                            &read.series,
                            data,
                            SPEEDS[*s],
                            *case,
                            setting,
                        );
                        if let Some(cell) = cell {
                            keyed.push(((run, fi, si), cell));
                        }
                    }
                }
            }
        }
    }
    keyed.sort_by_key(|(key, _)| *key);
    Ok(keyed.into_iter().map(|(_, cell)| cell).collect())
}

/// The CSV of the counts: `speed,derivative,case,method,stack,within_95,within_60,scored`,
/// then the reference and the study's hover counts where it gives them (empty otherwise).
pub fn csv(counts: &[Count]) -> String {
    let mut out = String::from(
        "speed,derivative,case,method,stack,within_95,within_60,scored,reference,study_within_95,study_within_60\n",
    );
    for c in counts {
        let study = (c.speed == 0.0)
            .then(|| study_hover(c.derivative, c.case, c.method, c.stack))
            .flatten();
        let (s95, s60) = study.map_or((String::new(), String::new()), |s| {
            (s.within_95.to_string(), s.within_60.to_string())
        });
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{s95},{s60}\n",
            c.speed,
            c.derivative,
            c.case.name(),
            method_name(c.method),
            c.stack,
            c.within_95,
            c.within_60,
            c.scored,
            c.reference,
        ));
    }
    out
}

/// One markdown table per speed and derivative in the study's layout (rows: stacks;
/// columns: ideal DM, ideal MDM, turbulence DM, turbulence MDM; cells `95(60)`), the study's
/// hover count beside ours as `ours / study`.
pub fn markdown(counts: &[Count]) -> String {
    let mut out = String::new();
    let mut keys: Vec<(f64, &str)> = Vec::new();
    for c in counts {
        if !keys.contains(&(c.speed, c.derivative)) {
            keys.push((c.speed, c.derivative));
        }
    }
    let columns = [
        (Case::Ideal, Method::Delta),
        (Case::Ideal, Method::ModifiedDelta),
        (Case::Noisy, Method::Delta),
        (Case::Noisy, Method::ModifiedDelta),
    ];
    for (speed, name) in keys {
        let cells: Vec<&Count> = counts
            .iter()
            .filter(|c| c.speed == speed && c.derivative == name)
            .collect();
        let scored = cells.iter().map(|c| c.scored).max().unwrap_or(0);
        let table = (speed == 0.0)
            .then(|| study_hover(name, Case::Ideal, Method::Delta, 50))
            .flatten()
            .map_or(String::new(), |s| format!(", thesis Table {}", s.table));
        out.push_str(&format!(
            "\n### {name} at {speed} m/s{table}\n\nSteps within 5% (within 40%) of the reference, out of at most {scored}{}.\n\n| | ideal DM | ideal MDM | turbulence DM | turbulence MDM |\n|---|---|---|---|---|\n",
            if speed == 0.0 { "; ours / the study's" } else { "" }
        ));
        let mut stacks: Vec<usize> = cells.iter().map(|c| c.stack).collect();
        stacks.sort_unstable();
        stacks.dedup();
        for stack in stacks {
            out.push_str(&format!("| stack {stack} |"));
            for (case, method) in columns {
                let ours = cells
                    .iter()
                    .find(|c| c.case == case && c.method == method && c.stack == stack);
                let text = match ours {
                    None => "".to_owned(),
                    Some(c) => {
                        let study = (speed == 0.0)
                            .then(|| study_hover(name, case, method, stack))
                            .flatten()
                            .map_or(String::new(), |s| {
                                format!(" / {}({})", s.within_95, s.within_60)
                            });
                        format!(" {}({}){study}", c.within_95, c.within_60)
                    }
                };
                out.push_str(&format!("{text} |"));
            }
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_study_tables_are_carried_whole() {
        // 18 derivatives x 3 stacks x 4 columns.
        assert_eq!(STUDY_HOVER.lines().skip(1).count(), 216);
        let z = study_hover("Z_col", Case::Ideal, Method::Delta, 150).expect("Table 4.9");
        assert_eq!((z.table, z.within_95, z.within_60), ("4.9", 351, 397));
        let b = study_hover("B_lat", Case::Noisy, Method::ModifiedDelta, 150).expect("4.19");
        assert_eq!((b.within_95, b.within_60), (158, 180));
        assert!(study_hover("M_col", Case::Ideal, Method::Delta, 150).is_none());
    }

    #[test]
    fn a_part_of_the_grid_outside_it_is_refused_with_what_it_has() {
        let mut grid = Grid::full();
        for (speeds, case, method, stacks, named) in [
            (&[5.0][..], None, None, &[][..], "0, 10 and 20 m/s"),
            (&[], Some("windy"), None, &[], "ideal and noisy"),
            (&[], None, Some("LS"), &[], "DM and MDM"),
            (&[], None, None, &[120][..], "50, 100 and 150"),
        ] {
            let e = grid
                .narrow(speeds, case, method, stacks)
                .expect_err("outside the grid")
                .to_string();
            assert!(e.contains(named), "{e}");
        }
        assert_eq!(grid, Grid::full(), "a refused part leaves the grid whole");
        grid.narrow(&[20.0], Some("noisy"), Some("DM"), &[50])
            .expect("inside the grid");
        assert_eq!(
            (grid.speeds, grid.cases, grid.methods, grid.stacks),
            (vec![2], vec![Case::Noisy], vec![Method::Delta], vec![50])
        );
    }

    #[test]
    fn a_flight_or_air_out_of_range_is_refused_and_the_plan_kept() {
        let mut grid = Grid::full();
        for (start, unit, length) in [
            (Some(-1.0), None, None),
            (None, Some(0.0), None),
            (None, Some(f64::NAN), None),
            (None, None, Some(2.9)),
            (None, Some(1.0), Some(7.0)),
        ] {
            let e = grid
                .retime(start, unit, length)
                .expect_err("refused")
                .to_string();
            assert!(e.contains("longer than"), "{e}");
        }
        assert_eq!(grid.plan, FlightPlan::EVALUATION);
        grid.retime(Some(1.0), Some(1.0), Some(12.0))
            .expect("a 7 s multistep in 12 s");
        assert_eq!(grid.plan.steps, 600);
        for (w20, noise) in [
            (Some(-1.0), None),
            (Some(f64::INFINITY), None),
            (None, Some(1.5)),
        ] {
            let e = grid.set_air(w20, noise).expect_err("refused").to_string();
            assert!(e.contains("between 0 and 1"), "{e}");
        }
        grid.set_air(Some(3.8), Some(0.02)).expect("lighter air");
        assert_eq!(
            (
                grid.plan.noisy.turbulence_w20,
                grid.plan.noisy.sensor_noise,
                grid.plan.steps
            ),
            (3.8, 0.02, 600)
        );
        for share in [-0.5, f64::NAN, f64::INFINITY] {
            let e = grid
                .set_additive_noise(Some(share))
                .expect_err("refused")
                .to_string();
            assert!(e.contains("at least 0 and finite"), "{e}");
        }
        assert_eq!(
            grid.plan.additive_noise, 1.0,
            "a refused share changes nothing"
        );
        grid.set_additive_noise(Some(0.0))
            .expect("multiplicative noise only");
        assert_eq!(grid.plan.additive_noise, 0.0);
        for pair in ["X_a1", "Q=1", "X_a1=zero", "X_a1=0", "X_a1=inf"] {
            let e = grid
                .set_references(&[pair.to_string()])
                .expect_err("refused")
                .to_string();
            assert!(e.contains("NAME=VALUE"), "{e}");
        }
        assert!(grid.references.is_empty(), "a refused pair changes nothing");
        grid.set_references(&["X_a1=-9.81".to_string()])
            .expect("the reference of a model without download");
        assert_eq!(
            grid.references,
            vec![(derivative("X_a1").expect("known"), -9.81)]
        );
    }
}
