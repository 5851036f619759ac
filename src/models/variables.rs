//! Variable declarations: each model declares its variables exactly once, through a
//! [`Builder`]. The same table drives the runtime (value references, checks on set, which
//! variables may be set in which state) and the export (modelDescription.xml, documentation).
//!
//! Value references are the 0-based positions in `<ModelVariables>`, so a ModelStructure index
//! is `vr + 1`. Integer and Boolean values are stored as `f64` (exact for every `i32`).

use nalgebra::{SMatrix, SVector};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl VarType {
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

impl Variability {
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// One scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct VarDecl {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// Unit (Real only).
    pub unit: Option<&'static str>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: String,
    /// Outputs: the inputs it depends on at communication points (value references).
    pub depends: Vec<u32>,
    /// Outputs: the inputs and parameters it depends on in initialization mode.
    pub initial_depends: Vec<u32>,
}

impl VarDecl {
    /// May be set before `fmi2ExitInitializationMode`.
    pub fn settable_in_init(&self) -> bool {
        self.causality != Causality::Output
    }

    /// May be set in step-complete state (inputs and tunable parameters).
    pub fn settable_in_step(&self) -> bool {
        self.causality == Causality::Input || self.variability == Variability::Tunable
    }
}

/// A contiguous run of variables declared together (a scalar, vector or matrix).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Group {
    pub first: u32,
    pub len: u32,
}

impl Group {
    pub fn vrs(&self) -> impl Iterator<Item = u32> {
        self.first..self.first + self.len
    }

    pub fn at(&self, i: usize) -> u32 {
        debug_assert!((i as u32) < self.len);
        self.first + i as u32
    }
}

/// A log category the model declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
}

/// Categories every model declares. Warnings, discards, errors and fatals are always passed to
/// the logger; `logEvents` and `logCalls` only when debug logging enables them.
pub const LOG_CATEGORIES: [LogCategory; 6] = [
    LogCategory { name: "logEvents", description: "Model events: a collision detected or cleared, an IK target becoming unreachable or reachable again, entering or leaving a singular region." },
    LogCategory { name: "logStatusWarning", description: "Calls that return fmi2Warning, and warnings about parameters (e.g. an unstable friction step)." },
    LogCategory { name: "logStatusDiscard", description: "Steps that return fmi2Discard (diverged or refused), with the state rolled back." },
    LogCategory { name: "logStatusError", description: "Calls that return fmi2Error: wrong state, unknown value reference, invalid value." },
    LogCategory { name: "logStatusFatal", description: "Internal failures that return fmi2Fatal." },
    LogCategory { name: "logCalls", description: "Every FMI function call with its main arguments." },
];

/// How a known enters an unknown (FMI 2.0 `dependenciesKind`): `Dependent` is any function;
/// `Constant` a constant factor `c * v` (c known before initialization, e.g. `der(q) = qd`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DependencyKind {
    Dependent,
    Constant,
}

impl DependencyKind {
    pub fn xml_name(self) -> &'static str {
        match self {
            DependencyKind::Dependent => "dependent",
            DependencyKind::Constant => "constant",
        }
    }
}

/// One continuous state of the Model Exchange view: a Real variable, the variable that is its
/// time derivative (the XML's `derivative` attribute), and the knowns (states and inputs) the
/// derivative depends on (the ModelStructure `Derivatives` list), each with its kind.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousState {
    pub state: u32,
    pub derivative: u32,
    pub depends: Vec<u32>,
    /// The kind of each of `depends`: `Constant` (factor 1) where the derivative is itself a
    /// state (`der(q) = qd` on `qd`), else `Dependent`.
    pub kinds: Vec<DependencyKind>,
}

/// What a model is in Model Exchange, declared with its variables: its continuous states (in
/// the order of fmi2GetContinuousStates), the parameter whose value is the period of its time
/// events (at `startTime + k * period`, where [`crate::models::Model::sample`] runs), and
/// whether it keeps memory that fmi2CompletedIntegratorStep updates
/// ([`crate::models::Model::commit`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeView {
    pub states: Vec<ContinuousState>,
    pub sample_period: Option<u32>,
    pub needs_completed_integrator_step: bool,
}

/// Static description of one model: everything the XML, the docs and the runtime share.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub identifier: &'static str,
    pub description: &'static str,
    pub variables: Vec<VarDecl>,
    /// Extra documentation (HTML fragment): equations and notes for documentation/index.html.
    pub doc_html: &'static str,
    /// A short fmpy example for the documentation.
    pub example: &'static str,
    /// `DefaultExperiment tolerance` (the plants, whose solver honours it).
    pub default_tolerance: Option<f64>,
    /// The Model Exchange view.
    pub me: MeView,
    /// The model implements [`crate::models::Model::jacobian`], exact for every pair the
    /// ModelStructure lists (`providesDirectionalDerivative`).
    pub directional_derivatives: bool,
}

impl ModelInfo {
    pub fn var(&self, vr: u32) -> Option<&VarDecl> {
        self.variables.get(vr as usize)
    }

    /// The state whose derivative is `vr`, if any (the XML's `derivative` attribute).
    pub fn derivative_of(&self, vr: u32) -> Option<u32> {
        self.me
            .states
            .iter()
            .find(|s| s.derivative == vr)
            .map(|s| s.state)
    }

    /// Start values of every variable (0 where none), indexed by value reference.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| v.start.unwrap_or(0.0))
            .collect()
    }
}

/// The shape of a declared run: a scalar, a vector `name[i]` or a matrix `name[r,c]`.
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    Scalar,
    Vector(usize),
    Matrix(usize, usize),
}

/// Collects declarations in order.
pub struct Builder {
    identifier: &'static str,
    description: &'static str,
    vars: Vec<VarDecl>,
    default_tolerance: Option<f64>,
    /// (state, derivative, extra dependencies) runs, element by element.
    states: Vec<(Group, Group, Vec<Group>)>,
    me: MeView,
    directional_derivatives: bool,
}

/// One declaration being built (fluent): `b.input("q", Shape::Vector(6)).unit("rad").add()`.
pub struct Decl<'b> {
    builder: &'b mut Builder,
    names: Vec<String>,
    ty: VarType,
    causality: Causality,
    variability: Variability,
    units: Vec<&'static str>,
    starts: Vec<f64>,
    min: Option<f64>,
    max: Option<f64>,
    description: String,
    depends: Vec<Group>,
    /// Per element: dependencies instead of `depends` (where elements differ, as `J[6,6]`).
    depends_each: Option<Vec<Vec<Group>>>,
    state_depends: Vec<Group>,
    initial_depends: Vec<Group>,
}

impl Builder {
    pub fn new(identifier: &'static str, description: &'static str) -> Self {
        Builder {
            identifier,
            description,
            vars: Vec::new(),
            default_tolerance: None,
            states: Vec::new(),
            me: MeView::default(),
            directional_derivatives: false,
        }
    }

    /// Model Exchange: `state` (a run of Real variables) is a continuous state whose time
    /// derivative is the run `derivative`, element by element. The derivative depends on the
    /// states in `depends`, on the inputs it declares in its own `depends`, and on itself where
    /// it is a state too (`qd` as the derivative of `q`).
    pub fn continuous_state(&mut self, state: Group, derivative: Group, depends: &[Group]) {
        assert_eq!(
            state.len, derivative.len,
            "a state and its derivative have one size"
        );
        self.states.push((state, derivative, depends.to_vec()));
    }

    /// Model Exchange: time events at `startTime + k * period` (k = 0, 1, ...), `period` the
    /// value of this Real parameter; [`crate::models::Model::sample`] runs at each.
    pub fn time_events(&mut self, period: Group) {
        self.me.sample_period = Some(period.first);
    }

    /// Model Exchange: the model updates memory at fmi2CompletedIntegratorStep
    /// (`completedIntegratorStepNotNeeded="false"`).
    pub fn needs_completed_integrator_step(&mut self) {
        self.me.needs_completed_integrator_step = true;
    }

    /// The model provides its exact Jacobian ([`crate::models::Model::jacobian`]) for every
    /// declared dependency: `providesDirectionalDerivative="true"`.
    pub fn exact_jacobian(&mut self) {
        self.directional_derivatives = true;
    }

    /// The `DefaultExperiment tolerance` of the model.
    pub fn default_tolerance(&mut self, tolerance: f64) {
        self.default_tolerance = Some(tolerance);
    }

    fn decl(
        &mut self,
        name: &str,
        shape: Shape,
        causality: Causality,
        variability: Variability,
    ) -> Decl<'_> {
        let names = match shape {
            Shape::Scalar => vec![name.to_string()],
            Shape::Vector(n) => vector_names(name, n),
            Shape::Matrix(r, c) => matrix_names(name, r, c),
        };
        Decl {
            builder: self,
            names,
            ty: VarType::Real,
            causality,
            variability,
            units: Vec::new(),
            starts: Vec::new(),
            min: None,
            max: None,
            description: String::new(),
            depends: Vec::new(),
            depends_each: None,
            state_depends: Vec::new(),
            initial_depends: Vec::new(),
        }
    }

    /// A continuous Real input.
    pub fn input(&mut self, name: &str, shape: Shape) -> Decl<'_> {
        self.decl(name, shape, Causality::Input, Variability::Continuous)
    }

    /// A fixed Real parameter (`.tunable()` makes it tunable).
    pub fn param(&mut self, name: &str, shape: Shape) -> Decl<'_> {
        self.decl(name, shape, Causality::Parameter, Variability::Fixed)
    }

    /// A continuous Real output.
    pub fn output(&mut self, name: &str, shape: Shape) -> Decl<'_> {
        self.decl(name, shape, Causality::Output, Variability::Continuous)
    }

    pub fn finish(mut self, doc_html: &'static str, example: &'static str) -> ModelInfo {
        let state_vrs: Vec<u32> = self.states.iter().flat_map(|(s, _, _)| s.vrs()).collect();
        for (state, derivative, depends) in &self.states {
            for i in 0..state.len as usize {
                let dvr = derivative.at(i);
                let mut deps: Vec<u32> = depends.iter().flat_map(|g| g.vrs()).collect();
                deps.extend(self.vars[dvr as usize].depends.iter().copied());
                if state_vrs.contains(&dvr) {
                    deps.push(dvr);
                }
                deps.sort_unstable();
                deps.dedup();
                let kinds = deps
                    .iter()
                    .map(|&k| {
                        if k == dvr {
                            DependencyKind::Constant
                        } else {
                            DependencyKind::Dependent
                        }
                    })
                    .collect();
                self.me.states.push(ContinuousState {
                    state: state.at(i),
                    derivative: dvr,
                    depends: deps,
                    kinds,
                });
            }
        }
        ModelInfo {
            identifier: self.identifier,
            description: self.description,
            variables: self.vars,
            doc_html,
            example,
            default_tolerance: self.default_tolerance,
            me: self.me,
            directional_derivatives: self.directional_derivatives,
        }
    }
}

impl Decl<'_> {
    fn discrete_type(mut self, ty: VarType) -> Self {
        self.ty = ty;
        if self.variability == Variability::Continuous {
            self.variability = Variability::Discrete;
        }
        self
    }

    pub fn integer(self) -> Self {
        self.discrete_type(VarType::Integer)
    }

    pub fn boolean(self) -> Self {
        self.discrete_type(VarType::Boolean)
    }

    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// One unit for every element.
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.units = vec![unit; self.names.len()];
        self
    }

    /// A unit per element.
    pub fn units(mut self, unit: impl Fn(usize) -> &'static str) -> Self {
        self.units = (0..self.names.len()).map(unit).collect();
        self
    }

    /// The same start value for every element.
    pub fn start(mut self, x: f64) -> Self {
        self.starts = vec![x; self.names.len()];
        self
    }

    /// A start value per element.
    pub fn starts(mut self, xs: &[f64]) -> Self {
        assert_eq!(
            xs.len(),
            self.names.len(),
            "start values for {:?}",
            self.names.first()
        );
        self.starts = xs.to_vec();
        self
    }

    pub fn min(mut self, x: f64) -> Self {
        self.min = Some(x);
        self
    }

    pub fn max(mut self, x: f64) -> Self {
        self.max = Some(x);
        self
    }

    pub fn desc(mut self, d: &str) -> Self {
        self.description = d.to_string();
        self
    }

    /// Outputs: direct dependencies on inputs at communication points.
    pub fn depends(mut self, groups: &[Group]) -> Self {
        self.depends.extend_from_slice(groups);
        self
    }

    /// Outputs: the inputs element `i` depends on, where the elements of a run differ (each
    /// element's exact dependencies, e.g. `J[4..6, j]` only on `q[1..j-1]`).
    pub fn depends_each(mut self, f: impl Fn(usize) -> Vec<Group>) -> Self {
        self.depends_each = Some((0..self.names.len()).map(f).collect());
        self
    }

    /// Outputs: dependencies on continuous states (Model Exchange's knowns besides the inputs;
    /// runs declared as states with [`Builder::continuous_state`]). Listed in `<Outputs>` but
    /// not in `<InitialUnknowns>` (there the states are unknowns themselves).
    pub fn depends_on_states(mut self, states: &[Group]) -> Self {
        self.state_depends.extend_from_slice(states);
        self
    }

    /// Outputs: further dependencies (parameters) in initialization mode.
    pub fn init_depends(mut self, groups: &[Group]) -> Self {
        self.initial_depends.extend_from_slice(groups);
        self
    }

    /// Add the declaration; returns its run of value references.
    pub fn add(self) -> Group {
        let b = self.builder;
        let first = b.vars.len() as u32;
        let flatten = |gs: &[Group]| gs.iter().flat_map(|g| g.vrs()).collect::<Vec<u32>>();
        let mut depends = flatten(&self.depends);
        let mut initial_depends = flatten(&self.initial_depends);
        initial_depends.extend(depends.iter().copied());
        depends.extend(flatten(&self.state_depends));
        depends.sort_unstable();
        depends.dedup();
        initial_depends.sort_unstable();
        initial_depends.dedup();
        let needs_start = self.causality != Causality::Output;
        assert!(
            !needs_start || self.starts.len() == self.names.len(),
            "{:?} needs start values",
            self.names[0]
        );
        assert!(
            self.ty != VarType::Real || self.units.len() == self.names.len(),
            "{:?} needs a unit",
            self.names[0]
        );
        for (i, name) in self.names.into_iter().enumerate() {
            let (depends, initial_depends) = match &self.depends_each {
                None => (depends.clone(), initial_depends.clone()),
                Some(each) => {
                    let mut d = flatten(&each[i]);
                    d.extend(depends.iter().copied());
                    d.sort_unstable();
                    d.dedup();
                    let mut init = initial_depends.clone();
                    init.extend(d.iter().copied());
                    init.sort_unstable();
                    init.dedup();
                    (d, init)
                }
            };
            b.vars.push(VarDecl {
                name,
                vr: first + i as u32,
                ty: self.ty,
                causality: self.causality,
                variability: self.variability,
                unit: if self.ty == VarType::Real {
                    Some(self.units[i])
                } else {
                    None
                },
                start: self.starts.get(i).copied(),
                min: self.min,
                max: self.max,
                description: self.description.clone(),
                depends,
                initial_depends,
            });
        }
        Group {
            first,
            len: b.vars.len() as u32 - first,
        }
    }
}

/// Names `base[1]`..`base[n]`.
pub fn vector_names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

/// Names `base[1,1]`..`base[rows,cols]`, row-major.
pub fn matrix_names(base: &str, rows: usize, cols: usize) -> Vec<String> {
    let mut v = Vec::with_capacity(rows * cols);
    for r in 1..=rows {
        for c in 1..=cols {
            v.push(format!("{base}[{r},{c}]"));
        }
    }
    v
}

/// The current values of an instance, indexed by value reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

impl Values {
    #[inline]
    pub fn get(&self, vr: u32) -> f64 {
        self.0[vr as usize]
    }

    #[inline]
    pub fn set(&mut self, vr: u32, x: f64) {
        self.0[vr as usize] = x;
    }

    #[inline]
    pub fn scalar(&self, g: Group) -> f64 {
        self.0[g.first as usize]
    }

    #[inline]
    pub fn int(&self, g: Group) -> i32 {
        self.0[g.first as usize] as i32
    }

    #[inline]
    pub fn set_scalar(&mut self, g: Group, x: f64) {
        self.0[g.first as usize] = x;
    }

    #[inline]
    pub fn set_bool(&mut self, g: Group, b: bool) {
        self.0[g.first as usize] = if b { 1.0 } else { 0.0 };
    }

    #[inline]
    pub fn vector<const N: usize>(&self, g: Group) -> SVector<f64, N> {
        debug_assert_eq!(g.len as usize, N);
        let s = g.first as usize;
        SVector::<f64, N>::from_fn(|i, _| self.0[s + i])
    }

    #[inline]
    pub fn set_vector<const N: usize>(&mut self, g: Group, v: &SVector<f64, N>) {
        debug_assert_eq!(g.len as usize, N);
        let s = g.first as usize;
        self.0[s..s + N].copy_from_slice(v.as_slice());
    }

    /// Store a matrix row-major (the order of the declared names).
    #[inline]
    pub fn set_matrix<const R: usize, const C: usize>(&mut self, g: Group, m: &SMatrix<f64, R, C>) {
        debug_assert_eq!(g.len as usize, R * C);
        let s = g.first as usize;
        for r in 0..R {
            for c in 0..C {
                self.0[s + r * C + c] = m[(r, c)];
            }
        }
    }
}
