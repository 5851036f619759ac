//! The Jacobian a model exposes for its declared dependencies ([`super::Model::jacobian`]).
//!
//! Rows are the differentiable unknowns: the Real outputs (in Model Exchange the state
//! derivatives are Real outputs too). Columns are the knowns: the Real inputs, and in Model
//! Exchange the continuous states. The storage is dense, row-major, sized once at instantiation
//! (no allocation when it is filled); a model writes blocks of it with nalgebra fixed-size
//! matrices, by the [`Group`]s it declared. A block whose rows or columns are not unknowns or
//! knowns of this instance (a state column in Co-Simulation) is skipped, so a model writes the
//! same blocks in both interfaces.
//!
//! The structure is the declaration's: an entry a model leaves untouched is a structural zero,
//! and the test of `models::tests` checks that the nonzeros of every model's Jacobian are
//! exactly the declared `dependencies`.

use super::variables::{Causality, Group, ModelInfo, VarType};
use nalgebra::SMatrix;

/// No row or column.
const NONE: u32 = u32::MAX;

/// A dense Jacobian of the unknowns with respect to the knowns of one instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    /// Value references of the rows (unknowns) and columns (knowns), ascending.
    rows: Vec<u32>,
    cols: Vec<u32>,
    /// Row and column of each value reference ([`NONE`] where it is no unknown or known).
    row_of: Vec<u32>,
    col_of: Vec<u32>,
    /// Rows x columns, row-major.
    data: Vec<f64>,
    /// Model Exchange: the outputs that are continuous states (their rows are the identity on
    /// their own state column).
    state_outputs: Vec<u32>,
}

impl Jacobian {
    /// The Jacobian of an instance of the model `info` (`model_exchange`: states are knowns).
    pub fn new(info: &ModelInfo, model_exchange: bool) -> Self {
        let n = info.variables.len();
        let rows: Vec<u32> = info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let mut cols: Vec<u32> = info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let mut state_outputs = Vec::new();
        if model_exchange {
            for s in &info.me.states {
                cols.push(s.state);
                if info.variables[s.state as usize].causality == Causality::Output {
                    state_outputs.push(s.state);
                }
            }
        }
        cols.sort_unstable();
        cols.dedup();
        let mut row_of = vec![NONE; n];
        for (i, &vr) in rows.iter().enumerate() {
            row_of[vr as usize] = i as u32;
        }
        let mut col_of = vec![NONE; n];
        for (i, &vr) in cols.iter().enumerate() {
            col_of[vr as usize] = i as u32;
        }
        let data = vec![0.0; rows.len() * cols.len()];
        Jacobian {
            rows,
            cols,
            row_of,
            col_of,
            data,
            state_outputs,
        }
    }

    /// The unknowns (value references of the rows).
    pub fn unknowns(&self) -> &[u32] {
        &self.rows
    }

    /// The knowns (value references of the columns).
    pub fn knowns(&self) -> &[u32] {
        &self.cols
    }

    /// The row of the unknown `vr`, if it is one.
    #[inline]
    pub fn row(&self, vr: u32) -> Option<usize> {
        match self.row_of.get(vr as usize) {
            Some(&r) if r != NONE => Some(r as usize),
            _ => None,
        }
    }

    /// The column of the known `vr`, if it is one.
    #[inline]
    pub fn col(&self, vr: u32) -> Option<usize> {
        match self.col_of.get(vr as usize) {
            Some(&c) if c != NONE => Some(c as usize),
            _ => None,
        }
    }

    /// The entry at (row, column) (indices from [`Jacobian::row`], [`Jacobian::col`]).
    #[inline]
    pub fn at(&self, row: usize, col: usize) -> f64 {
        self.data[row * self.cols.len() + col]
    }

    /// `d unknown / d known`, if both are in the lists.
    pub fn get(&self, unknown: u32, known: u32) -> Option<f64> {
        Some(self.at(self.row(unknown)?, self.col(known)?))
    }

    /// Every entry zero (before a model writes its blocks).
    pub fn clear(&mut self) {
        self.data.fill(0.0);
    }

    /// The rows of the outputs that are states: the identity on their own column (the model
    /// leaves them alone; called by the FMI layer after the model's blocks).
    pub fn finish(&mut self) {
        for i in 0..self.state_outputs.len() {
            let vr = self.state_outputs[i];
            if let (Some(r), Some(c)) = (self.row(vr), self.col(vr)) {
                let n = self.cols.len();
                self.data[r * n..(r + 1) * n].fill(0.0);
                self.data[r * n + c] = 1.0;
            }
        }
    }

    /// Set one entry; nothing when `unknown` or `known` is not in this instance's lists.
    #[inline]
    pub fn set(&mut self, unknown: u32, known: u32, x: f64) {
        if let (Some(r), Some(c)) = (self.row(unknown), self.col(known)) {
            let n = self.cols.len();
            self.data[r * n + c] = x;
        }
    }

    /// Write `m` as `d unknown / d known`: row i of `m` is element i of the run `unknown` (a
    /// matrix output in the row-major order of its names), column j element j of `known`.
    pub fn block<const R: usize, const C: usize>(
        &mut self,
        unknown: Group,
        known: Group,
        m: &SMatrix<f64, R, C>,
    ) {
        debug_assert_eq!(unknown.len as usize, R);
        debug_assert_eq!(known.len as usize, C);
        // A run of unknowns or knowns is all in the lists or all out (one declaration).
        let (Some(r0), Some(c0)) = (self.row(unknown.first), self.col(known.first)) else {
            return;
        };
        let n = self.cols.len();
        for i in 0..R {
            let r = self.row_of[unknown.first as usize + i] as usize;
            debug_assert_eq!(r, r0 + i);
            let row = &mut self.data[r * n..(r + 1) * n];
            for j in 0..C {
                let c = self.col_of[known.first as usize + j] as usize;
                debug_assert_eq!(c, c0 + j);
                row[c] = m[(i, j)];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::variables::Values;
    use crate::models::{visit_all, Model, ModelVisitor, NoLog};

    /// `providesDirectionalDerivative` (the declaration's flag) says exactly whether the model
    /// implements [`Model::jacobian`], in both interfaces, for every model of every robot.
    #[test]
    fn the_flag_follows_the_hook() {
        struct Check(Vec<String>);
        impl ModelVisitor for Check {
            fn visit<M: Model>(&mut self) {
                let info = M::info();
                for me in [false, true] {
                    let mut values = Values(info.start_values());
                    let mut m = M::new(&values);
                    if me {
                        m.model_exchange();
                    }
                    m.start(&values, &mut NoLog, 0.0, true);
                    m.evaluate(&mut values, &mut NoLog);
                    let mut jac = Jacobian::new(info, me);
                    let ok = m.jacobian(&values, &mut jac).is_ok();
                    if ok != info.directional_derivatives {
                        self.0
                            .push(format!("{} (ME {me}): hook {ok}", info.identifier));
                    }
                }
            }
        }
        let mut c = Check(Vec::new());
        visit_all(&mut c);
        assert!(c.0.is_empty(), "{:?}", c.0);
    }
}
