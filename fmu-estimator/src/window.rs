//! The moving window (thesis 4.4.3: a first-in-first-out stack) of the latest samples, each
//! the network inputs followed by the channel values. Storage is allocated once.

use crate::signals::{N_CHANNELS, N_INPUTS};

/// Values in one sample: inputs, then channels.
pub const SAMPLE_LEN: usize = N_INPUTS + N_CHANNELS;

/// A ring buffer of up to `capacity` samples.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Window {
    capacity: usize,
    data: Vec<f64>,
    /// Index of the oldest sample.
    head: usize,
    len: usize,
}

impl Window {
    /// An empty window of `capacity` samples.
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity,
            data: vec![0.0; capacity * SAMPLE_LEN],
            head: 0,
            len: 0,
        }
    }

    /// Samples held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no sample is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Most samples held.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Whether the window holds `capacity` samples.
    pub fn is_full(&self) -> bool {
        self.len == self.capacity
    }

    /// Appends a sample, dropping the oldest when full.
    pub fn push(&mut self, sample: &[f64; SAMPLE_LEN]) {
        let slot = (self.head + self.len) % self.capacity;
        self.data[slot * SAMPLE_LEN..(slot + 1) * SAMPLE_LEN].copy_from_slice(sample);
        if self.len < self.capacity {
            self.len += 1;
        } else {
            self.head = (self.head + 1) % self.capacity;
        }
    }

    /// Empties the window.
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    /// The storage slot of the `k`-th oldest sample (stable while the sample is held).
    pub fn slot(&self, k: usize) -> usize {
        (self.head + k) % self.capacity
    }

    /// The storage slot the next sample will take.
    pub fn next_slot(&self) -> usize {
        (self.head + self.len) % self.capacity
    }

    /// The `k`-th oldest sample (0 = oldest).
    pub fn sample(&self, k: usize) -> &[f64] {
        let slot = (self.head + k) % self.capacity;
        &self.data[slot * SAMPLE_LEN..(slot + 1) * SAMPLE_LEN]
    }

    /// Whether the buffer, its head and length are consistent with its capacity (a window
    /// read back from a serialized state); what is wrong if not.
    pub fn check(&self) -> Result<(), String> {
        let consistent = self.capacity >= 1
            && self.capacity.checked_mul(SAMPLE_LEN) == Some(self.data.len())
            && self.head < self.capacity
            && self.len <= self.capacity;
        if consistent {
            Ok(())
        } else {
            Err(format!(
                "window of {} samples with {} values, head {}, length {}",
                self.capacity,
                self.data.len(),
                self.head,
                self.len
            ))
        }
    }

    /// Memory held (bytes).
    pub fn memory_bytes(&self) -> usize {
        8 * self.data.capacity() + std::mem::size_of::<Self>()
    }
}
