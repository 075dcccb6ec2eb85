//! Markdown tables as the evaluation binaries write them.

/// The header row and separator line of a table with these column titles, each line ending
/// in a newline: `| a | b |` then `|---|---|`.
pub fn table_header<S: AsRef<str>>(titles: &[S]) -> String {
    let mut md = String::from("|");
    for t in titles {
        md.push(' ');
        md.push_str(t.as_ref());
        md.push_str(" |");
    }
    md.push_str("\n|");
    md.push_str(&"---|".repeat(titles.len()));
    md.push('\n');
    md
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_header_has_one_separator_per_title() {
        assert_eq!(
            super::table_header(&["speed", "axis"]),
            "| speed | axis |\n|---|---|\n"
        );
    }
}
