//! `documentation/index.html` of an FMU: its hand-written description followed by a table
//! of every variable, from the same declarations the model description is generated from
//! (so the page cannot go stale).

use fmi2_export::VariableTable;
use fmi2_export::description::{real_text, start_value_text};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The documentation page for FMU `name` with the variables of `table`.
pub fn render(name: &str, table: &VariableTable, about: &str) -> String {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}.fmu</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style>\n</head>\n<body>\n{about}\n\
         <h2>Variables</h2>\n<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>bounds</th><th>description</th></tr>\n"
    );
    for v in table.variables() {
        let bound = |b: Option<f64>| b.map(real_text).unwrap_or_default();
        let bounds = if v.min.is_some() || v.max.is_some() {
            format!("[{}, {}]", bound(v.min), bound(v.max))
        } else {
            String::new()
        };
        html += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.causality.name(),
            v.variability.name(),
            v.var_type.name(),
            escape(v.unit.unwrap_or_default()),
            escape(&v.start.as_ref().map(start_value_text).unwrap_or_default()),
            escape(&bounds),
            escape(v.description)
        );
    }
    html += "</table>\n</body>\n</html>\n";
    html
}
