//! `documentation/index.html` of an FMU: its hand-written description followed by a table
//! of every variable read from the model description (so the page cannot go stale).

use quick_xml::Reader;
use quick_xml::events::Event;

#[derive(Default)]
struct Row {
    name: String,
    causality: String,
    variability: String,
    description: String,
    kind: String,
    unit: String,
    start: String,
    bounds: String,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn attrs(e: &quick_xml::events::BytesStart<'_>) -> Result<Vec<(String, String)>, String> {
    e.attributes()
        .map(|a| {
            let a = a.map_err(|e| e.to_string())?;
            let key = a.key.as_ref().to_owned();
            let value = a
                .normalized_value(quick_xml::XmlVersion::Explicit1_0)
                .map_err(|e| e.to_string())?
                .into_owned();
            Ok((key, value))
        })
        .collect()
}

fn get(list: &[(String, String)], key: &str) -> String {
    list.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.clone())
        .unwrap_or_default()
}

/// The variables of a model description, one row each.
fn rows(xml: &str) -> Result<Vec<Row>, String> {
    let mut reader = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut current: Option<Row> = None;
    loop {
        match reader.read_event().map_err(|e| e.to_string())? {
            Event::Start(e) | Event::Empty(e) => {
                let tag = e.name().as_ref().to_owned();
                let a = attrs(&e)?;
                if tag == "ScalarVariable" {
                    current = Some(Row {
                        name: get(&a, "name"),
                        causality: get(&a, "causality"),
                        variability: get(&a, "variability"),
                        description: get(&a, "description"),
                        ..Row::default()
                    });
                } else if let Some(row) = current.as_mut()
                    && matches!(tag.as_str(), "Real" | "Integer" | "Boolean" | "String")
                {
                    row.kind = tag;
                    row.unit = get(&a, "unit");
                    row.start = get(&a, "start");
                    let (lo, hi) = (get(&a, "min"), get(&a, "max"));
                    if !lo.is_empty() || !hi.is_empty() {
                        row.bounds = format!("[{lo}, {hi}]");
                    }
                }
            }
            Event::End(e) if e.name().as_ref() == "ScalarVariable" => {
                if let Some(row) = current.take() {
                    out.push(row);
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(out)
}

/// The documentation page for FMU `name`.
pub fn render(name: &str, model_description: &str, about: &str) -> Result<String, String> {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}.fmu</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style>\n</head>\n<body>\n{about}\n\
         <h2>Variables</h2>\n<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>bounds</th><th>description</th></tr>\n"
    );
    for r in rows(model_description)? {
        html += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&r.name),
            r.causality,
            r.variability,
            r.kind,
            escape(&r.unit),
            escape(&r.start),
            escape(&r.bounds),
            escape(&r.description)
        );
    }
    html += "</table>\n</body>\n</html>\n";
    Ok(html)
}
