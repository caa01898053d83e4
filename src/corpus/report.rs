//! The corpus results and their three renderings: CSV, a Markdown summary, an HTML page with
//! thumbnails (sortable by clicking a column header).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::classify::Outcome;
use crate::compare::FlipStats;

/// FLIP means at or below this are a match (the brief's threshold).
pub const FLIP_MATCH: f64 = 0.02;
/// A looser threshold reported alongside.
pub const FLIP_CLOSE: f64 = 0.05;

/// Everything measured for one scene.
#[derive(Debug, Clone)]
pub struct SceneResult {
    /// Path relative to the corpus folder, with `/` separators.
    pub name: String,
    pub outcome: Outcome,
    /// FLIP of whitted's image against POV-Ray's (when both rendered).
    pub flip: Option<FlipStats>,
    pub whitted_seconds: Option<f64>,
    pub povray_seconds: Option<f64>,
    /// "ok", "not run", or why POV-Ray made no image.
    pub povray_status: String,
    /// Thumbnail paths relative to the report folder.
    pub povray_thumb: Option<String>,
    pub whitted_thumb: Option<String>,
    pub heatmap_thumb: Option<String>,
}

impl SceneResult {
    /// POV-Ray's wall time over whitted's, when both rendered.
    pub fn speedup(&self) -> Option<f64> {
        match (self.povray_seconds, self.whitted_seconds, &self.outcome) {
            (Some(p), Some(w), Outcome::Rendered) if self.povray_status == "ok" => {
                Some(p / w.max(1e-9))
            }
            _ => None,
        }
    }
}

/// Counts behind the headline.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Headline {
    pub total: usize,
    pub rendered: usize,
    pub within_match: usize,
    pub within_close: usize,
}

impl std::fmt::Display for Headline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} of {} scenes render; {} within FLIP {FLIP_MATCH}, {} within {FLIP_CLOSE}",
            self.rendered, self.total, self.within_match, self.within_close
        )
    }
}

/// "N of M scenes render; K within FLIP 0.02, J within 0.05".
pub fn headline(results: &[SceneResult]) -> Headline {
    let means: Vec<f64> = results
        .iter()
        .filter_map(|r| r.flip.map(|s| s.mean))
        .collect();
    Headline {
        total: results.len(),
        rendered: results
            .iter()
            .filter(|r| r.outcome == Outcome::Rendered)
            .count(),
        within_match: means.iter().filter(|&&m| m <= FLIP_MATCH).count(),
        within_close: means.iter().filter(|&&m| m <= FLIP_CLOSE).count(),
    }
}

/// How many scenes each unsupported feature blocks, most first (ties by name).
pub fn unsupported_counts(results: &[SceneResult]) -> Vec<(String, usize)> {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for r in results {
        if let Outcome::Unsupported(features) = &r.outcome {
            for f in features {
                *counts.entry(f).or_default() += 1;
            }
        }
    }
    let mut list: Vec<(String, usize)> = counts
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    list.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    list
}

/// Number of scenes per outcome kind, in a fixed order.
pub fn outcome_counts(results: &[SceneResult]) -> Vec<(&'static str, usize)> {
    let kinds = [
        "rendered",
        "unsupported",
        "parse-error",
        "eval-error",
        "render-failure",
        "crash",
        "timeout",
    ];
    kinds
        .iter()
        .map(|&k| (k, results.iter().filter(|r| r.outcome.kind() == k).count()))
        .collect()
}

fn opt(value: Option<f64>, digits: usize) -> String {
    value.map(|v| format!("{v:.digits$}")).unwrap_or_default()
}

/// One CSV field, quoted when it contains a comma, a quote or a line break (RFC 4180).
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The CSV file: a header line and one line per scene.
pub fn to_csv(results: &[SceneResult]) -> String {
    let mut out = String::from(
        "scene,outcome,detail,flip_mean,flip_median,flip_p95,flip_p99,flip_max,povray_seconds,whitted_seconds,speedup,povray_status\n",
    );
    for r in results {
        let fields = [
            r.name.clone(),
            r.outcome.kind().to_string(),
            r.outcome.detail(),
            opt(r.flip.map(|s| s.mean), 6),
            opt(r.flip.map(|s| s.median), 6),
            opt(r.flip.map(|s| s.p95), 6),
            opt(r.flip.map(|s| s.p99), 6),
            opt(r.flip.map(|s| s.max), 6),
            opt(r.povray_seconds, 3),
            opt(r.whitted_seconds, 3),
            opt(r.speedup(), 2),
            r.povray_status.clone(),
        ];
        let line: Vec<String> = fields.iter().map(|f| csv_field(f)).collect();
        out.push_str(&line.join(","));
        out.push('\n');
    }
    out
}

fn md_cell(text: &str) -> String {
    text.replace('|', "\\|").replace(['\n', '\r'], " ")
}

/// The Markdown summary: headline, outcome counts, unsupported features by scenes blocked, and every
/// scene (worst FLIP first, then the failures).
pub fn to_markdown(results: &[SceneResult], povray_available: bool) -> String {
    let mut out = String::from("# whitted corpus report\n\n");
    let _ = writeln!(out, "**{}**\n", headline(results));
    if !povray_available {
        out.push_str("POV-Ray was not available: no FLIP figures or speed ratios.\n\n");
    }
    out.push_str("| outcome | scenes |\n|---|---:|\n");
    for (kind, n) in outcome_counts(results) {
        let _ = writeln!(out, "| {kind} | {n} |");
    }
    let unsupported = unsupported_counts(results);
    if !unsupported.is_empty() {
        out.push_str(
            "\n## Unsupported features (by scenes blocked)\n\n| feature | scenes |\n|---|---:|\n",
        );
        for (feature, n) in &unsupported {
            let _ = writeln!(out, "| {} | {n} |", md_cell(feature));
        }
    }
    out.push_str("\n## Scenes\n\n| scene | outcome | FLIP mean | FLIP p95 | speed-up | detail |\n|---|---|---:|---:|---:|---|\n");
    for r in sorted_by_error(results) {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} |",
            md_cell(&r.name),
            r.outcome.kind(),
            opt(r.flip.map(|s| s.mean), 4),
            opt(r.flip.map(|s| s.p95), 4),
            r.speedup().map(|s| format!("{s:.2}x")).unwrap_or_default(),
            md_cell(&r.outcome.detail())
        );
    }
    out
}

/// Scenes with FLIP figures, worst first, then the rest by name.
pub fn sorted_by_error(results: &[SceneResult]) -> Vec<&SceneResult> {
    let mut list: Vec<&SceneResult> = results.iter().collect();
    list.sort_by(|a, b| match (a.flip, b.flip) {
        (Some(x), Some(y)) => y.mean.total_cmp(&x.mean),
        (Some(_), None) => std::cmp::Ordering::Less,
        (None, Some(_)) => std::cmp::Ordering::Greater,
        (None, None) => a
            .outcome
            .kind()
            .cmp(b.outcome.kind())
            .then_with(|| a.name.cmp(&b.name)),
    });
    list
}

/// HTML-escapes text for element content and attribute values.
pub fn html_escape(text: &str) -> String {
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

/// Percent-encodes what a relative URL must not contain raw.
fn url_escape(path: &str) -> String {
    let mut out = String::new();
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"/._-~".contains(&b) {
            out.push(b as char);
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}

const HTML_SCRIPT: &str = r#"
// Click a column header to sort by it (again to reverse). Cells carry data-v for numeric sorting;
// empty values always go last.
document.querySelectorAll('th[data-col]').forEach(function (th) {
  th.addEventListener('click', function () {
    var col = +th.dataset.col, body = document.querySelector('#scenes tbody');
    var asc = th.dataset.dir !== 'asc';
    th.dataset.dir = asc ? 'asc' : 'desc';
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = a.cells[col].dataset.v, y = b.cells[col].dataset.v;
      if (x === '' || y === '') return (x === '') - (y === '');
      var nx = parseFloat(x), ny = parseFloat(y);
      var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : (x < y ? -1 : x > y ? 1 : 0);
      return asc ? c : -c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
// Count the thumbnails that loaded (used by the report's own test in headless Chromium).
function countImages() {
  var images = Array.prototype.slice.call(document.images);
  var loaded = images.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  document.getElementById('images-loaded').textContent = loaded;
  document.getElementById('images-total').textContent = images.length;
  document.body.setAttribute('data-images-checked', 'yes');
}
window.addEventListener('load', countImages);
"#;

/// The HTML page: headline, unsupported features, and a sortable table with POV-Ray | whitted |
/// heat-map thumbnails per scene.
pub fn to_html(results: &[SceneResult]) -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>whitted corpus report</title>\n<style>\n\
         body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;vertical-align:top}\n\
         th[data-col]{cursor:pointer;background:#eee}td.num{text-align:right}img{display:block;max-width:160px}\n\
         .rendered{background:#efe}.unsupported{background:#ffe}.parse-error,.eval-error{background:#fee}.crash,.timeout,.render-failure{background:#fdd}\n\
         </style></head><body>\n<h1>whitted corpus report</h1>\n",
    );
    let _ = writeln!(
        out,
        "<p id=\"headline\"><b>{}</b></p>",
        html_escape(&headline(results).to_string())
    );
    out.push_str("<p>Thumbnails loaded: <span id=\"images-loaded\">?</span> of <span id=\"images-total\">?</span>.</p>\n");
    let unsupported = unsupported_counts(results);
    if !unsupported.is_empty() {
        out.push_str("<h2>Unsupported features (by scenes blocked)</h2>\n<ul>\n");
        for (feature, n) in &unsupported {
            let _ = writeln!(out, "<li>{} — {n}</li>", html_escape(feature));
        }
        out.push_str("</ul>\n");
    }
    out.push_str("<table id=\"scenes\"><thead><tr>");
    let headers = [
        "scene",
        "outcome",
        "FLIP mean",
        "FLIP p95",
        "POV-Ray s",
        "whitted s",
        "speed-up",
        "POV-Ray",
        "whitted",
        "heat-map",
        "detail",
    ];
    for (i, h) in headers.iter().enumerate() {
        if (7..=9).contains(&i) {
            let _ = write!(out, "<th>{h}</th>");
        } else {
            let _ = write!(out, "<th data-col=\"{i}\">{h}</th>");
        }
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for r in sorted_by_error(results) {
        let kind = r.outcome.kind();
        let _ = write!(out, "<tr class=\"{kind}\">");
        let text_cell = |out: &mut String, text: &str| {
            let t = html_escape(text);
            let _ = write!(out, "<td data-v=\"{t}\">{t}</td>");
        };
        let num_cell = |out: &mut String, value: Option<f64>, digits: usize| {
            let v = opt(value, 6);
            let shown = opt(value, digits);
            let _ = write!(out, "<td class=\"num\" data-v=\"{v}\">{shown}</td>");
        };
        text_cell(&mut out, &r.name);
        text_cell(&mut out, kind);
        num_cell(&mut out, r.flip.map(|s| s.mean), 4);
        num_cell(&mut out, r.flip.map(|s| s.p95), 4);
        num_cell(&mut out, r.povray_seconds, 2);
        num_cell(&mut out, r.whitted_seconds, 2);
        num_cell(&mut out, r.speedup(), 2);
        for (thumb, alt) in [
            (&r.povray_thumb, "POV-Ray"),
            (&r.whitted_thumb, "whitted"),
            (&r.heatmap_thumb, "FLIP heat-map"),
        ] {
            match thumb {
                Some(path) => {
                    let _ = write!(
                        out,
                        "<td><img src=\"{}\" alt=\"{alt} {}\" loading=\"eager\"></td>",
                        html_escape(&url_escape(path)),
                        html_escape(&r.name)
                    );
                }
                None => out.push_str("<td></td>"),
            }
        }
        let detail = if r.povray_status != "ok" && r.povray_status != "not run" {
            format!("{} (POV-Ray: {})", r.outcome.detail(), r.povray_status)
        } else {
            r.outcome.detail()
        };
        text_cell(&mut out, detail.trim());
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody></table>\n<script>");
    out.push_str(HTML_SCRIPT);
    out.push_str("</script>\n</body></html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stats(mean: f64) -> FlipStats {
        FlipStats {
            mean,
            median: mean,
            p95: mean * 2.0,
            p99: mean * 3.0,
            max: mean * 4.0,
        }
    }

    fn result(name: &str, outcome: Outcome, flip: Option<f64>) -> SceneResult {
        SceneResult {
            name: name.to_string(),
            flip: flip.map(stats),
            whitted_seconds: Some(0.5),
            povray_seconds: Some(2.0),
            povray_status: "ok".into(),
            povray_thumb: flip.map(|_| format!("images/{name}-povray.png")),
            whitted_thumb: flip.map(|_| format!("images/{name}-whitted.png")),
            heatmap_thumb: flip.map(|_| format!("images/{name}-flip.png")),
            outcome,
        }
    }

    fn sample() -> Vec<SceneResult> {
        vec![
            result("a.pov", Outcome::Rendered, Some(0.01)),
            result("b.pov", Outcome::Rendered, Some(0.03)),
            result("c.pov", Outcome::Rendered, Some(0.2)),
            result(
                "d.pov",
                Outcome::Unsupported(vec!["media".into(), "isosurface".into()]),
                None,
            ),
            result("e.pov", Outcome::Unsupported(vec!["media".into()]), None),
            result(
                "f, \"quoted\".pov",
                Outcome::ParseError("expected <x>".into()),
                None,
            ),
        ]
    }

    #[test]
    fn headline_counts() {
        let h = headline(&sample());
        assert_eq!(
            h,
            Headline {
                total: 6,
                rendered: 3,
                within_match: 1,
                within_close: 2
            }
        );
        assert_eq!(
            h.to_string(),
            "3 of 6 scenes render; 1 within FLIP 0.02, 2 within 0.05"
        );
    }

    #[test]
    fn unsupported_sorted_by_scenes_blocked() {
        assert_eq!(
            unsupported_counts(&sample()),
            vec![("media".to_string(), 2), ("isosurface".to_string(), 1)]
        );
    }

    #[test]
    fn csv_quotes_and_columns() {
        let csv = to_csv(&sample());
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 7);
        let columns = lines[0].split(',').count();
        assert_eq!(columns, 12);
        assert!(lines[1].starts_with(
            "a.pov,rendered,,0.010000,0.010000,0.020000,0.030000,0.040000,2.000,0.500,4.00,ok"
        ));
        assert!(lines[4].starts_with("d.pov,unsupported,media; isosurface,"));
        assert!(
            lines[6].starts_with("\"f, \"\"quoted\"\".pov\",parse-error,expected <x>,"),
            "{}",
            lines[6]
        );
        assert_eq!(csv_field("plain"), "plain");
    }

    #[test]
    fn markdown_summary() {
        let md = to_markdown(&sample(), true);
        assert!(md.contains("**3 of 6 scenes render; 1 within FLIP 0.02, 2 within 0.05**"));
        assert!(md.contains("| media | 2 |\n| isosurface | 1 |"));
        assert!(md.contains("| unsupported | 2 |"));
        // Worst FLIP first.
        let c = md.find("| c.pov |").unwrap();
        let a = md.find("| a.pov |").unwrap();
        assert!(c < a);
        assert!(to_markdown(&sample(), false).contains("POV-Ray was not available"));
    }

    #[test]
    fn html_page() {
        let html = to_html(&sample());
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert_eq!(html.matches("<img ").count(), 9);
        assert!(html.contains("src=\"images/a.pov-povray.png\""));
        assert!(html.contains("f, &quot;quoted&quot;.pov"));
        assert!(html.contains("expected &lt;x&gt;"));
        assert!(html.contains("id=\"images-loaded\""));
        assert_eq!(html.matches("<tr class=").count(), 6);
        assert!(html.find("c.pov").unwrap() < html.find("a.pov").unwrap());
    }

    #[test]
    fn escaping() {
        assert_eq!(
            html_escape("<a href='x'>&</a>"),
            "&lt;a href=&#39;x&#39;&gt;&amp;&lt;/a&gt;"
        );
        assert_eq!(url_escape("images/a b#1.png"), "images/a%20b%231.png");
    }

    #[test]
    fn speedup_needs_both_renders() {
        let mut r = result("a.pov", Outcome::Rendered, Some(0.01));
        assert_eq!(r.speedup(), Some(4.0));
        r.povray_status = "exit status 1".into();
        assert_eq!(r.speedup(), None);
        let failed = result("d.pov", Outcome::Timeout, None);
        assert_eq!(failed.speedup(), None);
    }
}
