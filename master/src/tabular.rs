//! Tables as text: a CSV field quoted where it must be, and a markdown table's header, for
//! the master's campaign summaries and the evaluation binaries alike.

/// `text` as one CSV field (RFC 4180): quoted, inner quotes doubled, when it holds a comma,
/// a quote or a line break; as it is otherwise.
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// The header row and rule of a markdown table with these column titles, each line ending
/// in a newline: `| a | b |` then `|---|---|`.
pub fn markdown_header<S: AsRef<str>>(titles: &[S]) -> String {
    let titles: Vec<&str> = titles.iter().map(AsRef::as_ref).collect();
    format!(
        "| {} |\n|{}\n",
        titles.join(" | "),
        "---|".repeat(titles.len())
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_field_with_a_comma_or_quote_is_quoted_and_others_are_not() {
        assert_eq!(csv_field("DI a priori"), "DI a priori");
        assert_eq!(csv_field("5 deg steps, calm"), "\"5 deg steps, calm\"");
        assert_eq!(csv_field("a \"b\", c"), "\"a \"\"b\"\", c\"");
        assert_eq!(csv_field("two\r\nlines"), "\"two\r\nlines\"");
    }

    #[test]
    fn a_header_has_one_rule_per_title() {
        assert_eq!(
            markdown_header(&["speed", "axis"]),
            "| speed | axis |\n|---|---|\n"
        );
    }
}
