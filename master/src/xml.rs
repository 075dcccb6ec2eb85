//! A small XML element tree with line numbers, on quick-xml: what the model-description and
//! SSP readers walk. Namespace prefixes are dropped (`ssd:Component` is `Component`).

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

/// One element.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Element {
    /// Local name (prefix removed).
    pub name: String,
    /// Attributes with local names, in document order.
    pub attributes: Vec<(String, String)>,
    /// Child elements in document order.
    pub children: Vec<Element>,
    /// Line of the start tag (1-based).
    pub line: usize,
}

/// A parse failure: line and message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct XmlError {
    /// Line of the failure.
    pub line: usize,
    /// The parser's message.
    pub message: String,
}

fn line_of(text: &str, pos: u64) -> usize {
    let end = (pos as usize).min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Line numbers of byte positions that only grow, counted incrementally (counting from the
/// start of the text for every event made parsing quadratic in the file's size).
#[derive(Default)]
struct Lines {
    /// Position up to which newlines are counted.
    pos: usize,
    /// Newlines before `pos`.
    newlines: usize,
}

impl Lines {
    fn at(&mut self, text: &str, pos: u64) -> usize {
        let end = (pos as usize).min(text.len());
        if end < self.pos {
            return line_of(text, pos);
        }
        self.newlines += text.as_bytes()[self.pos..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.pos = end;
        self.newlines + 1
    }
}

/// The deepest nesting accepted. Model descriptions and SSDs nest a handful of levels; a
/// tree thousands deep would overflow the stack when it is dropped (recursively).
pub const MAX_DEPTH: usize = 256;

fn local(name: &str) -> String {
    name.rsplit(':').next().unwrap_or(name).to_owned()
}

fn element(e: &BytesStart<'_>, line: usize) -> Result<Element, XmlError> {
    let mut attributes = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| XmlError {
            line,
            message: err.to_string(),
        })?;
        let value = a
            .normalized_value(quick_xml::XmlVersion::Explicit1_0)
            .map_err(|err| XmlError {
                line,
                message: err.to_string(),
            })?
            .into_owned();
        attributes.push((local(a.key.as_ref()), value));
    }
    Ok(Element {
        name: local(e.name().as_ref()),
        attributes,
        children: Vec::new(),
        line,
    })
}

/// Parses `text` into its root element.
pub fn parse(text: &str) -> Result<Element, XmlError> {
    let mut reader = Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Element> = Vec::new();
    let mut root = None;
    let mut lines = Lines::default();
    loop {
        let pos = reader.buffer_position();
        let event = match reader.read_event() {
            Ok(event) => event,
            Err(e) => {
                return Err(XmlError {
                    line: lines.at(text, reader.error_position()),
                    message: e.to_string(),
                });
            }
        };
        let line = lines.at(text, pos + 1);
        match event {
            Event::Start(e) => {
                if stack.len() >= MAX_DEPTH {
                    return Err(XmlError {
                        line,
                        message: format!("elements are nested more than {MAX_DEPTH} deep"),
                    });
                }
                stack.push(element(&e, line)?)
            }
            Event::Empty(e) => {
                let el = element(&e, line)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => {
                        return Err(XmlError {
                            line,
                            message: "more than one root element".into(),
                        });
                    }
                }
            }
            Event::End(_) => {
                let Some(el) = stack.pop() else {
                    return Err(XmlError {
                        line,
                        message: "unmatched end tag".into(),
                    });
                };
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None if root.is_none() => root = Some(el),
                    None => {
                        return Err(XmlError {
                            line,
                            message: "more than one root element".into(),
                        });
                    }
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(XmlError {
            line: line_of(text, text.len() as u64),
            message: format!(
                "the file ends inside <{}> (opened at line {})",
                open.name, open.line
            ),
        });
    }
    root.ok_or_else(|| XmlError {
        line: 1,
        message: "no root element".into(),
    })
}

impl Element {
    /// The attribute's value.
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The first child with this name.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    /// All children with this name.
    pub fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The children of the first child called `container` that are called `name`.
    pub fn nested<'a>(
        &'a self,
        container: &'a str,
        name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.child(container)
            .into_iter()
            .flat_map(move |c| c.all(name))
    }

    /// A numeric attribute: `Ok(None)` when absent, `Err` when present but not a number.
    pub fn number(&self, key: &str) -> Result<Option<f64>, XmlError> {
        match self.attr(key) {
            None => Ok(None),
            Some(v) => v.trim().parse().map(Some).map_err(|_| XmlError {
                line: self.line,
                message: format!("<{}> {key}=\"{v}\" is not a number", self.name),
            }),
        }
    }

    /// A boolean attribute (`true`/`1`), false when absent.
    pub fn flag(&self, key: &str) -> bool {
        matches!(self.attr(key), Some("true" | "1"))
    }

    /// An error at this element's line.
    pub fn error(&self, message: impl Into<String>) -> XmlError {
        XmlError {
            line: self.line,
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builds_a_tree_with_lines_and_local_names() {
        let root = parse("<?xml version=\"1.0\"?>\n<a:Root x=\"1\">\n  <a:Child y=\"2\"/>\n  <b>\n  </b>\n</a:Root>\n")
            .expect("parses");
        assert_eq!(root.name, "Root");
        assert_eq!(root.line, 2);
        assert_eq!(root.child("Child").map(|c| c.line), Some(3));
        assert_eq!(root.child("Child").and_then(|c| c.attr("y")), Some("2"));
        assert_eq!(root.children.len(), 2);
    }

    #[test]
    fn truncated_and_mismatched_documents_name_the_line() {
        let e = parse("<a>\n<b>\n").expect_err("truncated");
        assert!(e.message.contains("ends inside"), "{e}");
        let e = parse("<a>\n<b></c>\n</a>").expect_err("mismatched");
        assert_eq!(e.line, 2, "{e}");
    }
}
