//! The asset viewer's HTML page: the three.js bundle `viewer/dist/viewer.js` (built from `viewer/src/viewer.js`
//! by `npm run build` in `viewer/`, committed with three.js's licence) included in the binary, so neither `view`
//! nor `export` needs npm or a network at run time, and a page that tells it where the model and lights are.
//!
//! The bundle (three.js, its GLTFLoader, HDRLoader, EXRLoader, OrbitControls and the viewer, minified: about
//! 0.7 MB) is embedded rather than fetched from a CDN so that the viewer works offline and always matches the
//! glTF the binary writes.

use base64::Engine;

/// The bundled viewer script.
const VIEWER_JS: &str = include_str!("../../../viewer/dist/viewer.js");

/// Where the page finds the asset: URLs (relative, absolute or `data:`).
pub struct ViewerSources {
    /// The `.glb`.
    pub model: String,
    /// The learned light (`environment.hdr`), if the asset has one.
    pub environment: Option<String>,
    /// A light the user chose (`view --envmap F`): its URL and file name.
    pub user_environment: Option<(String, String)>,
}

/// A `data:` URL of `bytes` (what makes `viewer.html` self-contained: browsers refuse to fetch `file://` files).
pub fn data_url(mime: &str, bytes: &[u8]) -> String {
    format!(
        "data:{mime};base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

/// The viewer page for `sources`, titled `title`.
pub fn viewer_html(title: &str, sources: &ViewerSources) -> String {
    let config = serde_json::json!({
        "model": sources.model,
        "environment": sources.environment,
        "userEnvironment": sources.user_environment.as_ref().map(|(url, _)| url),
        "userEnvironmentName": sources.user_environment.as_ref().map(|(_, name)| name),
    });
    // `<` escaped so that no string can close the script element early.
    let config = config.to_string().replace('<', "\\u003c");
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{title}</title>\n\
         <style>{STYLE}</style>\n</head>\n<body>\n\
         <script>window.FACTORED_NEUS_VIEWER = {config};</script>\n\
         <script>\n{VIEWER_JS}\n</script>\n</body>\n</html>\n",
        title = crate::report::escape(title),
    )
}

const STYLE: &str = "html, body { margin: 0; height: 100%; overflow: hidden; background: #000; \
    font: 13px system-ui, sans-serif; color: #eee; } canvas { display: block; } \
    #panel { position: absolute; top: 8px; left: 8px; padding: 8px 10px; background: rgba(20, 20, 20, 0.8); \
    border-radius: 6px; display: flex; flex-direction: column; gap: 6px; } \
    #panel .hint { color: #aaa; } #status { position: absolute; bottom: 8px; left: 8px; color: #f88; }";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_page_carries_the_bundle_and_its_sources_without_closing_the_script() {
        let sources = ViewerSources {
            model: "model.glb".into(),
            environment: Some("environment.hdr".into()),
            user_environment: Some(("/light".into(), "</script>.hdr".into())),
        };
        let page = viewer_html("a <run>", &sources);
        assert!(page.contains("<title>a &lt;run&gt;</title>"));
        assert!(page.contains(r#""model":"model.glb""#), "{}", &page[..600]);
        assert!(page.contains("\\u003c/script>.hdr"));
        assert_eq!(page.matches("</script>").count(), 2);
        assert!(
            page.contains("SPDX-License-Identifier: MIT"),
            "three.js's licence"
        );
        assert_eq!(
            data_url("text/plain", b"hi!"),
            "data:text/plain;base64,aGkh"
        );
    }
}
