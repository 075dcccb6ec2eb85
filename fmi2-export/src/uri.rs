//! Decoding of the `fmuResourceLocation` URI into a directory path.

use std::path::PathBuf;

/// The directory a `file:` URI names: `file:///p`, `file:/p` and `file://localhost/p`,
/// percent-decoded. Other schemes and hosts are refused with a reason.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // file://host/path: only an empty host or localhost names this machine.
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("\"{uri}\" names the remote host \"{host}\""));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("\"{uri}\" has no absolute path"));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent escape in \"{s}\""))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("\"{s}\" does not decode to UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_three_forms_of_a_local_file_uri_decode_to_the_same_path() {
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(
                resource_dir_from_uri(uri),
                Ok(PathBuf::from("/tmp/my fmu/resources"))
            );
        }
    }

    #[test]
    fn remote_hosts_other_schemes_and_bad_escapes_are_refused() {
        assert!(resource_dir_from_uri("file://server/share").is_err());
        assert!(resource_dir_from_uri("http://x/y").is_err());
        assert!(resource_dir_from_uri("file:///a%zz").is_err());
        assert!(resource_dir_from_uri("file:relative").is_err());
    }
}
