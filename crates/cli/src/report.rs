//! `report.html`: one self-contained page per run folder (images are linked by relative path inside the folder).

use std::fmt::Write;
use std::path::Path;

/// A figure: an image file (relative to the run folder) with a caption.
pub struct Figure {
    /// Path relative to the report.
    pub src: String,
    /// Caption under the image.
    pub caption: String,
}

/// Builds the page section by section.
pub struct Report {
    title: String,
    body: String,
}

impl Report {
    /// An empty report with a page title.
    pub fn new(title: &str) -> Self {
        Self {
            title: title.to_owned(),
            body: String::new(),
        }
    }

    /// A section heading.
    pub fn heading(&mut self, text: &str) {
        let _ = writeln!(self.body, "<h2>{}</h2>", escape(text));
    }

    /// A paragraph of plain text.
    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", escape(text));
    }

    /// A table with a header row.
    pub fn table(&mut self, header: &[&str], rows: &[Vec<String>]) {
        self.body.push_str("<table>\n<tr>");
        for h in header {
            let _ = write!(self.body, "<th>{}</th>", escape(h));
        }
        self.body.push_str("</tr>\n");
        for row in rows {
            self.body.push_str("<tr>");
            for cell in row {
                let _ = write!(self.body, "<td>{}</td>", escape(cell));
            }
            self.body.push_str("</tr>\n");
        }
        self.body.push_str("</table>\n");
    }

    /// A grid of figures, `columns` per row (images scale to the column width; click opens full size).
    pub fn figures(&mut self, figures: &[Figure], columns: usize) {
        let _ = writeln!(
            self.body,
            "<div class=\"grid\" style=\"grid-template-columns: repeat({}, 1fr)\">",
            columns.max(1)
        );
        for f in figures {
            let src = escape(&f.src);
            let _ = writeln!(
                self.body,
                "<figure><a href=\"{src}\"><img src=\"{src}\" alt=\"{cap}\" loading=\"lazy\"></a><figcaption>{cap}</figcaption></figure>",
                cap = escape(&f.caption)
            );
        }
        self.body.push_str("</div>\n");
    }

    /// An interactive page (relative to the report) in a frame, with a link to open it on its own.
    pub fn embed(&mut self, src: &str, caption: &str) {
        let src = escape(src);
        let _ = writeln!(
            self.body,
            "<figure><iframe src=\"{src}\" title=\"{cap}\" loading=\"lazy\"></iframe>\
             <figcaption>{cap} (<a href=\"{src}\">open on its own</a>)</figcaption></figure>",
            cap = escape(caption)
        );
    }

    /// The finished HTML document.
    pub fn finish(&self) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n<h1>{title}</h1>\n{body}</body>\n</html>\n",
            title = escape(&self.title),
            body = self.body
        )
    }
}

const STYLE: &str = "body { font-family: system-ui, sans-serif; max-width: 1400px; margin: 2em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.7em; text-align: left; font-variant-numeric: tabular-nums; }
th { background: #f3f3f3; }
.grid { display: grid; gap: 0.8em; margin: 1em 0; }
figure { margin: 0; }
img { width: 100%; image-rendering: pixelated; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #555; }
iframe { width: 100%; height: 640px; border: 1px solid #ddd; }
";

/// Escapes text for HTML element content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// `path` relative to `root` when it lies inside it, else as an absolute file URL-able path.
pub(crate) fn relative(root: &Path, path: &Path) -> Option<String> {
    let absolute = std::path::absolute(path).ok()?;
    let root = std::path::absolute(root).ok()?;
    match absolute.strip_prefix(&root) {
        Ok(inside) => Some(inside.display().to_string()),
        Err(_) => Some(format!("file://{}", absolute.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_escapes_text_and_lists_every_figure() {
        let mut report = Report::new("run <1>");
        report.heading("Metrics & more");
        report.table(&["metric", "value"], &[vec!["psnr".into(), "31.2".into()]]);
        report.figures(
            &[
                Figure {
                    src: "renders/a.png".into(),
                    caption: "view \"a\"".into(),
                },
                Figure {
                    src: "renders/b.png".into(),
                    caption: "view b".into(),
                },
            ],
            2,
        );
        let html = report.finish();
        assert!(html.contains("<title>run &lt;1&gt;</title>"));
        assert!(html.contains("Metrics &amp; more"));
        assert!(html.contains("<td>31.2</td>"));
        assert_eq!(html.matches("<figure>").count(), 2);
        assert!(html.contains("view &quot;a&quot;"));
        report.embed("asset/viewer.html", "the asset");
        assert!(
            report
                .finish()
                .contains("<iframe src=\"asset/viewer.html\" title=\"the asset\"")
        );
    }
}
