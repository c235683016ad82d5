//! Text into HTML, and PNG bytes into `data:` URIs.

use base64::Engine;

/// `text` with the five characters HTML gives meaning escaped, safe in
/// element text and in double-quoted attributes.
///
/// ```
/// assert_eq!(cel_report::html::escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
/// ```
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// PNG bytes as a `data:image/png;base64,…` URI.
pub fn png_data_uri(png: &[u8]) -> String {
    format!(
        "data:image/png;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(png)
    )
}

/// Escaped text whose `backquoted` spans become `<code>` (rule texts and
/// hints quote commands and attribute names that way).
///
/// ```
/// assert_eq!(
///     cel_report::html::with_code("run `celkit bake` on <it>"),
///     "run <code>celkit bake</code> on &lt;it&gt;"
/// );
/// assert_eq!(cel_report::html::with_code("a `b"), "a `b");
/// ```
pub fn with_code(text: &str) -> String {
    let parts: Vec<&str> = text.split('`').collect();
    if parts.len().is_multiple_of(2) {
        return escape(text);
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                format!("<code>{}</code>", escape(part))
            } else {
                escape(part)
            }
        })
        .collect()
}
