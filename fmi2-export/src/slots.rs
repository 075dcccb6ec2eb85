//! A variable table with the model's own tag for each variable ("where its value lives"),
//! found by base type and value reference in constant time: the part of a model's variable
//! list every FMU here needs beside the table the export layer checks calls against.

use crate::model::ModelError;
use crate::variables::{VarType, VariableSpec, VariableTable};

/// A [`VariableTable`] and a tag of type `S` per variable.
#[derive(Debug, Clone)]
pub struct SlottedVariables<S: Copy> {
    /// The table the export layer checks calls against.
    pub table: VariableTable,
    /// Tags by value reference, per base type (Real, Integer, Boolean, String).
    slots: [Vec<Option<S>>; 4],
}

impl<S: Copy> SlottedVariables<S> {
    /// The tag of a variable.
    pub fn slot(&self, ty: VarType, vr: u32) -> Option<S> {
        self.slots[type_index(ty)]
            .get(vr as usize)
            .copied()
            .flatten()
    }
}

impl<S: Copy> SlottedVariables<S> {
    /// Fills `values` with `read(slot)` for each value reference of base type `ty`; a
    /// reference with no such variable, or one `read` gives nothing for, is an error naming it.
    pub fn fill<T>(
        &self,
        ty: VarType,
        vrs: &[u32],
        values: &mut [T],
        mut read: impl FnMut(S) -> Option<T>,
    ) -> Result<(), ModelError> {
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self
                .slot(ty, *vr)
                .and_then(&mut read)
                .ok_or_else(|| ModelError::Failed(format!("no {} variable {vr}", ty.name())))?;
        }
        Ok(())
    }
}

fn type_index(ty: VarType) -> usize {
    match ty {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

/// Collects variables in model-description order with their tags.
#[derive(Debug, Clone)]
pub struct SlotBuilder<S: Copy> {
    /// The variables so far.
    pub specs: Vec<VariableSpec>,
    /// Their tags, index-aligned with `specs`.
    pub tags: Vec<S>,
}

impl<S: Copy> Default for SlotBuilder<S> {
    fn default() -> Self {
        Self {
            specs: Vec::new(),
            tags: Vec::new(),
        }
    }
}

impl<S: Copy> SlotBuilder<S> {
    /// Appends a variable and its tag.
    pub fn push(&mut self, spec: VariableSpec, slot: S) {
        self.specs.push(spec);
        self.tags.push(slot);
    }

    /// The finished table.
    pub fn finish(self) -> SlottedVariables<S> {
        let mut slots: [Vec<Option<S>>; 4] = Default::default();
        for (spec, &tag) in self.specs.iter().zip(&self.tags) {
            let list = &mut slots[type_index(spec.var_type)];
            let vr = spec.vr as usize;
            if list.len() <= vr {
                list.resize(vr + 1, None);
            }
            list[vr] = Some(tag);
        }
        SlottedVariables {
            table: VariableTable::new(self.specs),
            slots,
        }
    }
}
