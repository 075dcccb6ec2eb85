//! `campaign.json` in a campaign's output folder: which campaign the folder holds (absolute
//! paths of the campaign file, system and FMU folders), its paired axes and its runs' ids.
//! Written by `cosim campaign run` and `expand --pending`; read by the table (which rows
//! are the campaign's now) and the report (rerun commands, paired comparisons).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::CampaignError;
use super::expand::RunSpec;
use super::file::Campaign;

/// The file's name.
pub const ORIGIN: &str = "campaign.json";

/// What `campaign.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Origin {
    /// The campaign file.
    pub campaign: PathBuf,
    /// The system.
    pub system: PathBuf,
    /// Folders searched for FMUs.
    pub fmus: Vec<PathBuf>,
    /// The axes whose settings fly the same seeds.
    pub paired_axes: Vec<String>,
    /// The ids of the campaign's runs, in expansion order.
    pub runs: Vec<String>,
}

/// `p` made absolute (and resolved, when it exists), for commands run from anywhere.
fn absolute(p: &Path) -> PathBuf {
    std::fs::canonicalize(p)
        .or_else(|_| std::path::absolute(p))
        .unwrap_or_else(|_| p.to_owned())
}

impl Origin {
    /// The origin of `campaign` expanded into `runs`.
    pub fn of(campaign: &Campaign, runs: &[RunSpec]) -> Self {
        Self {
            campaign: absolute(&campaign.path),
            system: absolute(&campaign.system),
            fmus: campaign.fmus.iter().map(|p| absolute(p)).collect(),
            paired_axes: campaign
                .axes
                .iter()
                .filter(|a| a.same_seed)
                .map(|a| a.name.clone())
                .collect(),
            runs: runs.iter().map(|r| r.place.id.clone()).collect(),
        }
    }

    /// Writes `dir/campaign.json`.
    pub fn write(&self, dir: &Path) -> Result<(), CampaignError> {
        let path = dir.join(ORIGIN);
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| CampaignError::Output(format!("{}: {e}", path.display())))?;
        std::fs::write(&path, format!("{text}\n"))
            .map_err(|e| CampaignError::Output(format!("{}: {e}", path.display())))
    }

    /// Reads `dir/campaign.json`, if the folder has one that parses.
    pub fn read(dir: &Path) -> Option<Self> {
        let text = std::fs::read_to_string(dir.join(ORIGIN)).ok()?;
        serde_json::from_str(&text).ok()
    }
}
