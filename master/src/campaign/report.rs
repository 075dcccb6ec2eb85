//! `report.html` of a campaign folder: how many runs finished and failed (with why, and the
//! commands that make a run again alone), and per metric its distribution over the campaign
//! (statistics, a histogram, box plots per axis setting) or, for a yes/no metric, its share
//! with a 95% Wilson interval per setting, and the runs at the extremes.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

use super::CampaignError;
use super::charts::{boxes, histogram, quantile};
use super::journal::{Row, Status};
use super::origin::Origin;

/// The report's file name.
pub const PAGE: &str = "report.html";
/// The folder of its images.
const IMAGES: &str = "report";

/// `k` successes in `n`: the share and its 95% Wilson score interval (Wilson 1927), which
/// stays within [0, 1] and is honest at shares near 0 or 1, where the normal one is not.
pub fn wilson(k: usize, n: usize) -> (f64, f64, f64) {
    if n == 0 {
        return (f64::NAN, 0.0, 1.0);
    }
    let (k, n, z) = (k as f64, n as f64, 1.959_963_984_540_054_f64);
    let p = k / n;
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z / (1.0 + z * z / n) * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    (p, (centre - half).max(0.0), (centre + half).min(1.0))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A file-name-safe form of a name.
fn slug(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}

/// The commands that make run `id` again alone, if the folder says which campaign it holds.
fn rerun(origin: Option<&Origin>, id: &str) -> String {
    let Some(o) = origin else {
        return String::new();
    };
    let fmus: String = o
        .fmus
        .iter()
        .map(|f| format!(" --fmus {}", escape(&f.display().to_string())))
        .collect();
    format!(
        "cosim campaign scenario {} --run {id} &gt; {id}.toml &amp;&amp; cosim run {}{fmus} --scenario {id}.toml --out out/{id}",
        escape(&o.campaign.display().to_string()),
        escape(&o.system.display().to_string())
    )
}

/// A run's place: scenario and axis settings.
fn place(r: &Row) -> String {
    let mut s = r.place.scenario.clone();
    for (a, l) in &r.place.axes {
        let _ = write!(s, ", {a} = {l}");
    }
    if let Some(k) = r.place.sample {
        let _ = write!(s, ", sample {k}");
    }
    escape(&s)
}

/// A run as a report line: its id and place, then the commands that make it alone.
fn run_item(r: &Row, origin: Option<&Origin>) -> String {
    format!(
        "<code>{}</code> {}<br><code>{}</code>",
        r.place.id,
        place(r),
        rerun(origin, &r.place.id)
    )
}

fn number(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "–".into()
    }
}

/// Writes the report into `dir` and returns the page's path.
pub fn write(dir: &Path, rows: &[&Row]) -> Result<PathBuf, CampaignError> {
    let out = |e: std::io::Error, p: &Path| CampaignError::Output(format!("{}: {e}", p.display()));
    let images = dir.join(IMAGES);
    std::fs::create_dir_all(&images).map_err(|e| out(e, &images))?;
    let origin = Origin::read(dir);
    let ok: Vec<&Row> = rows
        .iter()
        .copied()
        .filter(|r| r.status == Status::Ok)
        .collect();
    let failed: Vec<&Row> = rows
        .iter()
        .copied()
        .filter(|r| r.status == Status::Failed)
        .collect();
    let wall: f64 = rows.iter().map(|r| r.wall_time_s).sum();
    let mut workers: Vec<&str> = rows.iter().map(|r| r.worker.as_str()).collect();
    workers.sort_unstable();
    workers.dedup();
    let mut h = String::new();
    let title = origin
        .as_ref()
        .map_or("campaign".into(), |o| o.campaign.display().to_string());
    let _ = write!(
        h,
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>{t}</title><style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}td.l{{text-align:left}}code{{font-size:85%}}</style></head><body><h1>{t}</h1>",
        t = escape(&title)
    );
    let (p, lo, hi) = wilson(failed.len(), rows.len());
    let _ = write!(
        h,
        "<p>{} runs: {} ok, {} failed (failure rate {:.1}%, 95% interval {:.1}-{:.1}%). Worker time {:.1} s, {:.3} s per run, on {} workers ({}).</p>",
        rows.len(),
        ok.len(),
        failed.len(),
        100.0 * p,
        100.0 * lo,
        100.0 * hi,
        wall,
        wall / rows.len().max(1) as f64,
        workers.len(),
        escape(&workers.join(", "))
    );
    if !failed.is_empty() {
        h.push_str("<h2>Failed runs</h2><table><tr><th>run</th><th>why</th></tr>");
        for r in failed.iter().take(50) {
            let _ = write!(
                h,
                "<tr><td class=l>{}</td><td class=l>{}</td></tr>",
                run_item(r, origin.as_ref()),
                escape(r.error.as_deref().unwrap_or(""))
            );
        }
        h.push_str("</table>");
        if failed.len() > 50 {
            let _ = write!(
                h,
                "<p>… and {} more (see runs.parquet).</p>",
                failed.len() - 50
            );
        }
    }
    let mut metric_names: Vec<&str> = rows
        .iter()
        .flat_map(|r| r.metrics.keys().map(String::as_str))
        .collect();
    metric_names.sort_unstable();
    metric_names.dedup();
    let mut axes: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for r in rows {
        for (a, l) in &r.place.axes {
            let labels = axes.entry(a.as_str()).or_default();
            if !labels.contains(&l.as_str()) {
                labels.push(l.as_str());
            }
        }
    }
    for m in metric_names {
        let _ = write!(h, "<h2>{}</h2>", escape(m));
        let flags: Vec<(&Row, bool)> = ok
            .iter()
            .filter_map(|r| r.metrics.get(m).and_then(|v| v.as_bool()).map(|b| (*r, b)))
            .collect();
        if !flags.is_empty() {
            flag_section(&mut h, &flags, &axes, origin.as_ref());
            continue;
        }
        let values: Vec<(&Row, f64)> = ok
            .iter()
            .filter_map(|r| r.metrics.get(m).and_then(|v| v.as_f64()).map(|x| (*r, x)))
            .collect();
        number_section(&mut h, m, &values, &axes, &images, origin.as_ref())?;
    }
    h.push_str("</body></html>\n");
    let page = dir.join(PAGE);
    std::fs::write(&page, h).map_err(|e| out(e, &page))?;
    Ok(page)
}

/// A yes/no metric: its share overall and per axis setting, and the runs where it is no.
fn flag_section(
    h: &mut String,
    flags: &[(&Row, bool)],
    axes: &BTreeMap<&str, Vec<&str>>,
    origin: Option<&Origin>,
) {
    let yes = flags.iter().filter(|(_, b)| *b).count();
    let (p, lo, hi) = wilson(yes, flags.len());
    let _ = write!(
        h,
        "<p>true in {yes} of {} runs: {:.1}% (95% interval {:.1}-{:.1}%).</p>",
        flags.len(),
        100.0 * p,
        100.0 * lo,
        100.0 * hi
    );
    for (axis, labels) in axes {
        let _ = write!(
            h,
            "<table><tr><th>{}</th><th>runs</th><th>true</th><th>95% interval</th></tr>",
            escape(axis)
        );
        for l in labels {
            let sel: Vec<bool> = flags
                .iter()
                .filter(|(r, _)| r.place.axes.get(*axis).map(String::as_str) == Some(*l))
                .map(|(_, b)| *b)
                .collect();
            let k = sel.iter().filter(|b| **b).count();
            let (p, lo, hi) = wilson(k, sel.len());
            let _ = write!(
                h,
                "<tr><td class=l>{}</td><td>{}</td><td>{:.1}%</td><td>{:.1}-{:.1}%</td></tr>",
                escape(l),
                sel.len(),
                100.0 * p,
                100.0 * lo,
                100.0 * hi
            );
        }
        h.push_str("</table>");
    }
    let no: Vec<&&Row> = flags.iter().filter(|(_, b)| !*b).map(|(r, _)| r).collect();
    if !no.is_empty() {
        h.push_str("<p>false in:</p><ul>");
        for r in no.iter().take(20) {
            let _ = write!(h, "<li>{}</li>", run_item(r, origin));
        }
        h.push_str("</ul>");
    }
}

/// A numeric metric: statistics, histogram, box plots per axis, the largest values.
fn number_section(
    h: &mut String,
    name: &str,
    values: &[(&Row, f64)],
    axes: &BTreeMap<&str, Vec<&str>>,
    images: &Path,
    origin: Option<&Origin>,
) -> Result<(), CampaignError> {
    let mut v: Vec<f64> = values
        .iter()
        .map(|(_, x)| *x)
        .filter(|x| x.is_finite())
        .collect();
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        h.push_str("<p>no run reports a value.</p>");
        return Ok(());
    }
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt();
    let _ = write!(
        h,
        "<table><tr><th>runs</th><th>mean</th><th>sd</th><th>min</th><th>5%</th><th>median</th><th>95%</th><th>max</th></tr><tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr></table>",
        v.len(),
        number(mean),
        number(sd),
        number(v[0]),
        number(quantile(&v, 0.05)),
        number(quantile(&v, 0.5)),
        number(quantile(&v, 0.95)),
        number(v[v.len() - 1])
    );
    let file = format!("{}_histogram.png", slug(name));
    histogram(&images.join(&file), name, &v)?;
    let _ = write!(
        h,
        "<p><img src=\"{IMAGES}/{file}\" alt=\"histogram of {}\"></p>",
        escape(name)
    );
    for (axis, labels) in axes.iter().filter(|(_, l)| l.len() > 1) {
        let groups: Vec<(String, Vec<f64>)> = labels
            .iter()
            .map(|l| {
                let g = values
                    .iter()
                    .filter(|(r, _)| r.place.axes.get(*axis).map(String::as_str) == Some(*l))
                    .map(|(_, x)| *x)
                    .collect();
                ((*l).to_owned(), g)
            })
            .collect();
        let file = format!("{}_by_{}.png", slug(name), slug(axis));
        boxes(&images.join(&file), &format!("{name} by {axis}"), &groups)?;
        let _ = write!(
            h,
            "<p><img src=\"{IMAGES}/{file}\" alt=\"{} by {}\"></p>",
            escape(name),
            escape(axis)
        );
    }
    for axis in origin.iter().flat_map(|o| &o.paired_axes) {
        if let Some(labels) = axes.get(axis.as_str()) {
            paired_section(h, values, axis, labels);
        }
    }
    let mut largest: Vec<&(&Row, f64)> = values.iter().filter(|(_, x)| x.is_finite()).collect();
    largest.sort_by(|a, b| b.1.total_cmp(&a.1));
    h.push_str("<p>largest values:</p><ul>");
    for (r, x) in largest.iter().take(5) {
        let _ = write!(h, "<li>{} {}</li>", number(*x), run_item(r, origin));
    }
    h.push_str("</ul>");
    Ok(())
}

/// A paired comparison along `axis`: each other setting against the first, over the runs
/// that differ only in that setting (same scenario, other settings, sample and seed): the
/// share of pairs where the first is lower, with its 95% interval, and the median ratio;
/// over all pairs and per setting of each other axis.
fn paired_section(h: &mut String, values: &[(&Row, f64)], axis: &str, labels: &[&str]) {
    // Pair key → (the other axes' settings, setting → value).
    type Pairs<'a> = BTreeMap<String, (&'a BTreeMap<String, String>, BTreeMap<&'a str, f64>)>;
    let mut by_key: Pairs = BTreeMap::new();
    for (r, x) in values {
        let Some(l) = r.place.axes.get(axis) else {
            continue;
        };
        let others: Vec<String> = r
            .place
            .axes
            .iter()
            .filter(|(a, _)| a.as_str() != axis)
            .map(|(a, l)| format!("{a}={l}"))
            .collect();
        let key = format!(
            "{}|{}|{:?}|{}",
            r.place.scenario,
            others.join(","),
            r.place.sample,
            r.place.replicate
        );
        let entry = by_key
            .entry(key)
            .or_insert_with(|| (&r.place.axes, BTreeMap::new()));
        entry.1.insert(l.as_str(), *x);
    }
    let Some((first, others)) = labels.split_first() else {
        return;
    };
    let mut groups: Vec<(String, Option<(&str, &str)>)> = vec![("all pairs".into(), None)];
    let mut other_axes: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (settings, _) in by_key.values() {
        for (a, l) in settings.iter().filter(|(a, _)| a.as_str() != axis) {
            let ls = other_axes.entry(a.as_str()).or_default();
            if !ls.contains(&l.as_str()) {
                ls.push(l.as_str());
            }
        }
    }
    for (a, ls) in &other_axes {
        for l in ls {
            groups.push((format!("{a} = {l}"), Some((a, l))));
        }
    }
    for other in others {
        let _ = write!(
            h,
            "<p>paired by {axis}: runs that differ only in it (same seed, sample and other settings), {first} against {other}:</p><table><tr><th>pairs</th><th>runs</th><th>{first} lower</th><th>95% interval</th><th>ties</th><th>median {first}/{other}</th></tr>",
            axis = escape(axis),
            first = escape(first),
            other = escape(other),
        );
        for (title, only) in &groups {
            let pairs: Vec<(f64, f64)> = by_key
                .values()
                .filter(|(settings, _)| {
                    only.is_none_or(|(a, l)| settings.get(a).map(String::as_str) == Some(l))
                })
                .filter_map(|(_, m)| Some((*m.get(first)?, *m.get(other)?)))
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .collect();
            let lower = pairs.iter().filter(|(a, b)| a < b).count();
            let ties = pairs.iter().filter(|(a, b)| a == b).count();
            let (p, lo, hi) = wilson(lower, pairs.len() - ties);
            let mut ratios: Vec<f64> = pairs
                .iter()
                .filter(|(_, b)| *b != 0.0)
                .map(|(a, b)| a / b)
                .collect();
            ratios.sort_by(f64::total_cmp);
            let _ = write!(
                h,
                "<tr><td class=l>{}</td><td>{}</td><td>{:.1}%</td><td>{:.1}-{:.1}%</td><td>{ties}</td><td>{}</td></tr>",
                escape(title),
                pairs.len(),
                100.0 * p,
                100.0 * lo,
                100.0 * hi,
                number(quantile(&ratios, 0.5))
            );
        }
        h.push_str("</table>");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wilson_interval_holds_its_known_values() {
        // 0 of 10: the interval still reaches 27.8% (Wilson's formula, z = 1.96).
        let (p, lo, hi) = wilson(0, 10);
        assert_eq!(p, 0.0);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.2775).abs() < 1e-3, "{hi}");
        let (_, lo, hi) = wilson(50, 100);
        assert!(
            (lo - 0.4038).abs() < 1e-3 && (hi - 0.5962).abs() < 1e-3,
            "{lo} {hi}"
        );
    }
}
