//! The `fmuResourceLocation` argument of fmi2Instantiate (spec 2.1.5): a URI (RFC 3986) of
//! the FMU's unzipped `resources/` folder. Only local `file` URIs can be used: `file:///path`,
//! `file://localhost/path` and the short form `file:/path`, percent-encoded.

use std::path::PathBuf;

/// What a resource location says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ResourceLocation {
    /// A local folder (not checked for existence here).
    Local(PathBuf),
    /// Not usable as a folder: another scheme, a remote host. The text says why.
    Unusable(String),
}

/// Parses `uri`. A malformed `file` URI (bad percent escape, not UTF-8) is an `Err` with the
/// reason; any other scheme is [`ResourceLocation::Unusable`], which is fine for a model
/// that needs no resources.
pub fn parse(uri: &str) -> Result<ResourceLocation, String> {
    let Some((scheme, rest)) = uri.split_once(':') else {
        return Ok(ResourceLocation::Unusable(format!(
            "resource location {uri:?} is not a URI (no scheme)"
        )));
    };
    if !scheme.eq_ignore_ascii_case("file") {
        return Ok(ResourceLocation::Unusable(format!(
            "resource location {uri:?} has scheme {scheme:?}, not \"file\""
        )));
    }
    let path = match rest.strip_prefix("//") {
        // file://host/path: the authority runs up to the next '/'.
        Some(authority_and_path) => {
            let (authority, path) = match authority_and_path.find('/') {
                Some(slash) => authority_and_path.split_at(slash),
                None => (authority_and_path, ""),
            };
            if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
                return Ok(ResourceLocation::Unusable(format!(
                    "resource location {uri:?} names the remote host {authority:?}"
                )));
            }
            path
        }
        // file:/path
        None => rest,
    };
    if !path.starts_with('/') {
        return Err(format!(
            "resource location {uri:?} has no absolute path after \"file:\""
        ));
    }
    // Query and fragment are not part of the path (RFC 3986 section 3).
    let path = path.split(['?', '#']).next().unwrap_or(path);
    let decoded = percent_decode(path).map_err(|e| format!("resource location {uri:?}: {e}"))?;
    Ok(ResourceLocation::Local(PathBuf::from(decoded)))
}

/// RFC 3986 section 2.1: `%XX` is the byte 0xXX; the bytes must form UTF-8.
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent escape at byte {i}"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the decoded path is not UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn local(path: &str) -> Result<ResourceLocation, String> {
        Ok(ResourceLocation::Local(PathBuf::from(path)))
    }

    #[test]
    fn three_slash_form() {
        assert_eq!(
            parse("file:///tmp/fmu/resources"),
            local("/tmp/fmu/resources")
        );
        assert_eq!(
            parse("file:///tmp/fmu/resources/"),
            local("/tmp/fmu/resources/")
        );
    }

    #[test]
    fn one_slash_form() {
        assert_eq!(
            parse("file:/tmp/fmu/resources"),
            local("/tmp/fmu/resources")
        );
    }

    #[test]
    fn localhost_authority_and_uppercase_scheme() {
        assert_eq!(parse("file://localhost/tmp/r"), local("/tmp/r"));
        assert_eq!(parse("FILE:///tmp/r"), local("/tmp/r"));
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(
            parse("file:///tmp/my%20fmu/r%C3%A9sources"),
            local("/tmp/my fmu/résources")
        );
        assert_eq!(parse("file:///a%2fb"), local("/a/b"));
    }

    #[test]
    fn bad_escapes_are_errors() {
        assert!(parse("file:///tmp/%zz").is_err());
        assert!(parse("file:///tmp/%4").is_err());
        assert!(parse("file:///tmp/%ff").is_err()); // a lone 0xff is not UTF-8
    }

    #[test]
    fn other_schemes_and_hosts_are_unusable() {
        assert!(matches!(
            parse("http://example.org/r"),
            Ok(ResourceLocation::Unusable(_))
        ));
        assert!(matches!(
            parse("file://server/share/r"),
            Ok(ResourceLocation::Unusable(_))
        ));
        assert!(matches!(
            parse("/just/a/path"),
            Ok(ResourceLocation::Unusable(_))
        ));
    }

    #[test]
    fn relative_file_uri_is_an_error() {
        assert!(parse("file:relative/path").is_err());
    }

    #[test]
    fn query_and_fragment_are_dropped() {
        assert_eq!(parse("file:///tmp/r?x=1#top"), local("/tmp/r"));
    }
}
