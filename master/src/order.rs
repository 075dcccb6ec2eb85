//! The Gauss-Seidel order of a resolved system: producers before consumers, a cycle broken
//! at a component without direct feedthrough, and algebraic loops (a cycle of feedthrough
//! components, or a component's output fed back to its own input through feedthrough)
//! refused.

use crate::error::CosimError;
use crate::fmu::description::Variable;
use crate::system::{Endpoint, ResolvedSystem};

impl ResolvedSystem {
    /// Whether component `c` has direct feedthrough from a connected input to a connected
    /// output (per its ModelStructure).
    fn feedthrough(&self, c: usize) -> bool {
        let md = self.components[c].fmu.description();
        let inputs: Vec<&Variable> = self
            .links
            .iter()
            .filter_map(|l| match l.to {
                Endpoint::Component {
                    component,
                    variable,
                } if component == c => Some(&md.variables[variable]),
                _ => None,
            })
            .collect();
        self.links.iter().any(|l| match l.from {
            Endpoint::Component {
                component,
                variable,
            } if component == c => inputs
                .iter()
                .any(|i| md.feedthrough(&md.variables[variable], i)),
            _ => false,
        })
    }

    /// A cycle of connections from component `c`'s outputs to its own inputs in which each
    /// output depends directly on the input before it (an algebraic loop inside one FMU), as
    /// `c.out -> c.in` steps; `None` if there is none.
    fn self_loop(&self, c: usize) -> Option<Vec<String>> {
        let md = self.components[c].fmu.description();
        // The self-connections as (output, input) variable indices.
        let own: Vec<(usize, usize)> = self
            .links
            .iter()
            .filter_map(|l| match (l.from, l.to) {
                (
                    Endpoint::Component {
                        component: a,
                        variable: o,
                    },
                    Endpoint::Component {
                        component: b,
                        variable: i,
                    },
                ) if a == c && b == c => Some((o, i)),
                _ => None,
            })
            .collect();
        // Self-connection k leads to m when m's output depends directly on k's input.
        let next = |k: usize| -> Vec<usize> {
            (0..own.len())
                .filter(|&m| md.feedthrough(&md.variables[own[m].0], &md.variables[own[k].1]))
                .collect()
        };
        // Depth-first search for a cycle, keeping the path.
        fn visit(
            k: usize,
            next: &dyn Fn(usize) -> Vec<usize>,
            path: &mut Vec<usize>,
            done: &mut [bool],
        ) -> Option<Vec<usize>> {
            if let Some(at) = path.iter().position(|&p| p == k) {
                return Some(path[at..].to_vec());
            }
            if done[k] {
                return None;
            }
            path.push(k);
            for m in next(k) {
                if let Some(cycle) = visit(m, next, path, done) {
                    return Some(cycle);
                }
            }
            path.pop();
            done[k] = true;
            None
        }
        let mut done = vec![false; own.len()];
        for k in 0..own.len() {
            if let Some(cycle) = visit(k, &next, &mut Vec::new(), &mut done) {
                let name = &self.components[c].name;
                return Some(
                    cycle
                        .iter()
                        .map(|&k| {
                            format!(
                                "{name}.{} -> {name}.{}",
                                md.variables[own[k].0].name, md.variables[own[k].1].name
                            )
                        })
                        .collect(),
                );
            }
        }
        None
    }

    /// The Gauss-Seidel order: producers before consumers; a cycle is broken at a component
    /// without direct feedthrough. A cycle of components that all feed through, or a
    /// component whose output feeds its own input through direct feedthrough, is an
    /// algebraic loop and an error.
    pub fn gauss_seidel_order(&self) -> Result<Vec<usize>, CosimError> {
        let n = self.components.len();
        if let Some((c, steps)) = (0..n).find_map(|c| self.self_loop(c).map(|s| (c, s))) {
            let name = &self.components[c].name;
            return Err(CosimError::Invalid(format!(
                "{}: algebraic loop: {} feeds {name}'s output back to its own input, and {name}'s ModelStructure makes that output depend directly on that input; Gauss-Seidel cannot order it (use the Jacobi algorithm, which delays every connection by one step, or break the loop)",
                self.origin.display(),
                steps.join(", ")
            )));
        }
        let mut preds: Vec<Vec<usize>> = vec![Vec::new(); n];
        for l in &self.links {
            if let (
                Endpoint::Component { component: a, .. },
                Endpoint::Component { component: b, .. },
            ) = (l.from, l.to)
                && a != b
                && !preds[b].contains(&a)
            {
                preds[b].push(a);
            }
        }
        let feeds: Vec<bool> = (0..n).map(|c| self.feedthrough(c)).collect();
        let mut placed = vec![false; n];
        let mut order = Vec::with_capacity(n);
        while order.len() < n {
            let ready = (0..n).find(|&c| !placed[c] && preds[c].iter().all(|&p| placed[p]));
            let next = ready.or_else(|| (0..n).find(|&c| !placed[c] && !feeds[c]));
            match next {
                Some(c) => {
                    placed[c] = true;
                    order.push(c);
                }
                None => {
                    let stuck: Vec<&str> = (0..n)
                        .filter(|&c| !placed[c])
                        .map(|c| self.components[c].name.as_str())
                        .collect();
                    return Err(CosimError::Invalid(format!(
                        "{}: algebraic loop: {} form a cycle in which every component feeds its inputs straight through to its outputs; Gauss-Seidel cannot order it (use the Jacobi algorithm, which delays every connection by one step, or break the loop)",
                        self.origin.display(),
                        stuck.join(", ")
                    )));
                }
            }
        }
        Ok(order)
    }
}
