//! A model's Markdown (its README, say) as the HTML of `FmuModel::documentation`: headings,
//! paragraphs, lists, tables, fenced code, and inline code, emphasis and links. Headings go
//! down two levels (`#` → `<h3>`), under the page's own; links to files that are not in the
//! FMU (relative ones) keep their text only.

/// Text as HTML: `&`, `<`, `>` and `"` escaped.
pub fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Inline Markdown: `code`, **bold**, *emphasis*, [text](http…) links.
fn inline(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix('`') {
            if let Some(end) = r.find('`') {
                out.push_str(&format!("<code>{}</code>", escape_html(&r[..end])));
                rest = &r[end + 1..];
                continue;
            }
        }
        if let Some(r) = rest.strip_prefix("**") {
            if let Some(end) = r.find("**") {
                out.push_str(&format!("<strong>{}</strong>", inline(&r[..end])));
                rest = &r[end + 2..];
                continue;
            }
        }
        if let Some(r) = rest.strip_prefix('[') {
            if let Some((text, after)) = r.split_once("](") {
                if let Some(end) = after.find(')') {
                    let url = &after[..end];
                    if url.starts_with("http://") || url.starts_with("https://") {
                        out.push_str(&format!(
                            "<a href=\"{}\">{}</a>",
                            escape_html(url),
                            inline(text)
                        ));
                    } else {
                        out.push_str(&inline(text));
                    }
                    rest = &after[end + 1..];
                    continue;
                }
            }
        }
        if let Some(r) = rest
            .strip_prefix('*')
            .filter(|r| !r.starts_with([' ', '*']))
        {
            if let Some(end) = r.find('*') {
                out.push_str(&format!("<em>{}</em>", inline(&r[..end])));
                rest = &r[end + 1..];
                continue;
            }
        }
        let c = rest.chars().next().expect("not empty");
        out.push_str(&escape_html(&c.to_string()));
        rest = &rest[c.len_utf8()..];
    }
    out
}

fn bullet(s: &str) -> Option<&str> {
    s.strip_prefix("- ").or_else(|| s.strip_prefix("* "))
}

fn cells(line: &str) -> Vec<String> {
    let t = line.trim().trim_start_matches('|').trim_end_matches('|');
    t.split('|').map(|c| inline(c.trim())).collect()
}

/// The HTML of Markdown `text`.
pub fn markdown_html(text: &str) -> String {
    let mut out = String::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut para: Vec<&str> = Vec::new();
    let flush = |para: &mut Vec<&str>, out: &mut String| {
        if !para.is_empty() {
            out.push_str(&format!("<p>{}</p>\n", inline(&para.join(" "))));
            para.clear();
        }
    };
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i];
        let t = l.trim_start();
        if t.starts_with("```") {
            flush(&mut para, &mut out);
            let mut code = Vec::new();
            i += 1;
            while i < lines.len() && !lines[i].trim_start().starts_with("```") {
                code.push(lines[i]);
                i += 1;
            }
            out.push_str(&format!("<pre>{}</pre>\n", escape_html(&code.join("\n"))));
            i += 1;
            continue;
        }
        if t.is_empty() {
            flush(&mut para, &mut out);
            i += 1;
            continue;
        }
        let hashes = t.chars().take_while(|c| *c == '#').count();
        if (1..=6).contains(&hashes) && t[hashes..].starts_with(' ') {
            flush(&mut para, &mut out);
            let level = (hashes + 2).min(6);
            out.push_str(&format!(
                "<h{level}>{}</h{level}>\n",
                inline(t[hashes..].trim())
            ));
            i += 1;
            continue;
        }
        if t.starts_with('|') {
            flush(&mut para, &mut out);
            let mut rows = Vec::new();
            while i < lines.len() && lines[i].trim_start().starts_with('|') {
                rows.push(lines[i]);
                i += 1;
            }
            let is_rule = |r: &str| r.chars().all(|c| matches!(c, '|' | '-' | ':' | ' '));
            out.push_str("<table>\n");
            for (k, r) in rows.iter().enumerate() {
                if is_rule(r) {
                    continue;
                }
                let tag = if k == 0 && rows.get(1).is_some_and(|r| is_rule(r)) {
                    "th"
                } else {
                    "td"
                };
                out.push_str("<tr>");
                for c in cells(r) {
                    out.push_str(&format!("<{tag}>{c}</{tag}>"));
                }
                out.push_str("</tr>\n");
            }
            out.push_str("</table>\n");
            continue;
        }
        if bullet(t).is_some() {
            flush(&mut para, &mut out);
            out.push_str("<ul>\n");
            while i < lines.len() {
                let Some(item) = bullet(lines[i].trim_start()) else {
                    break;
                };
                let mut text = vec![item];
                i += 1;
                // continuation lines: indented, not a new item
                while i < lines.len()
                    && lines[i].starts_with("  ")
                    && bullet(lines[i].trim_start()).is_none()
                    && !lines[i].trim().is_empty()
                {
                    text.push(lines[i].trim());
                    i += 1;
                }
                out.push_str(&format!("<li>{}</li>\n", inline(&text.join(" "))));
            }
            out.push_str("</ul>\n");
            continue;
        }
        para.push(t);
        i += 1;
    }
    flush(&mut para, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::markdown_html;

    #[test]
    fn the_blocks_and_inlines_a_readme_uses() {
        let md = "# Robot\n\nA *compliant* arm with `k = 1e6` and **five** joints,\nsee [the paper](paper.md) or [FMI](https://fmi-standard.org).\n\n\
| a | b |\n|---|---:|\n| 1 < 2 | x |\n\n- one\n  more\n- two\n\n```sh\nmake demo && echo <ok>\n```\n";
        let h = markdown_html(md);
        assert!(h.contains("<h3>Robot</h3>"), "{h}");
        assert!(h.contains("<p>A <em>compliant</em> arm with <code>k = 1e6</code> and <strong>five</strong> joints, see the paper or <a href=\"https://fmi-standard.org\">FMI</a>.</p>"), "{h}");
        assert!(
            h.contains("<tr><th>a</th><th>b</th></tr>\n<tr><td>1 &lt; 2</td><td>x</td></tr>"),
            "{h}"
        );
        assert!(
            h.contains("<ul>\n<li>one more</li>\n<li>two</li>\n</ul>"),
            "{h}"
        );
        assert!(
            h.contains("<pre>make demo &amp;&amp; echo &lt;ok&gt;</pre>"),
            "{h}"
        );
        assert!(!h.contains("<ok>"));
    }
}
