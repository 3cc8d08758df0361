//! `factored-neus view`: the exported asset in the browser. A minimal HTTP server on 127.0.0.1 (never another
//! interface) serves the viewer page (`viewer_page`, three.js included in the binary), `model.glb`, the learned
//! light and, with `--envmap`, the user's HDR; it prints the URL and serves until interrupted.
//!
//! Only those files are served, by fixed names: no path from a request ever reaches the file system.

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use pipeline::{AssetLayout, RunLayout};

use crate::viewer_page::{ViewerSources, viewer_html};

/// The URL stem of the user's light (`--envmap`); its extension tells the page which loader to use.
const USER_LIGHT: &str = "your-light";

/// Options of `view`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder (its `asset` folder, as `export` writes it) or an asset folder.
    pub run: PathBuf,
    /// TCP port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8321)]
    pub port: u16,
    /// Also offer this lat-long HDR (Radiance .hdr or OpenEXR .exr) as a light, and start with it.
    #[arg(long)]
    pub envmap: Option<PathBuf>,
}

/// What the server hands out.
struct Served {
    page: Vec<u8>,
    asset: PathBuf,
    has_light: bool,
    user_light: Option<(String, PathBuf)>,
}

/// The asset folder of `run`: `run/asset` when it holds a model, else `run` itself when it does.
fn asset_folder(run: &Path) -> Result<PathBuf> {
    let nested = run.join(RunLayout::ASSET);
    for folder in [nested.as_path(), run] {
        if folder.join(AssetLayout::GLB).is_file() {
            return Ok(folder.to_path_buf());
        }
    }
    bail!(
        "{}: no such file; export the run first (`factored-neus export {}`)",
        nested.join(AssetLayout::GLB).display(),
        run.display()
    )
}

/// The user's light as (URL name, path), checked to exist and to be an HDR the page can read.
fn user_light(path: &Path) -> Result<(String, PathBuf)> {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let Some(extension) = extension.filter(|e| e == "hdr" || e == "exr") else {
        bail!(
            "{}: the viewer reads Radiance .hdr and OpenEXR .exr lights, not this file type",
            path.display()
        );
    };
    if !path.is_file() {
        bail!("{}: no such file", path.display());
    }
    Ok((format!("{USER_LIGHT}.{extension}"), path.to_path_buf()))
}

/// Runs `view`.
pub fn run(args: Args) -> Result<()> {
    let asset = asset_folder(&args.run)?;
    let user_light = args.envmap.as_deref().map(user_light).transpose()?;
    let has_light = asset.join(AssetLayout::ENVIRONMENT).is_file();
    let sources = ViewerSources {
        model: AssetLayout::GLB.into(),
        environment: has_light.then(|| AssetLayout::ENVIRONMENT.into()),
        user_environment: user_light.as_ref().map(|(url, path)| {
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            (url.clone(), name.into_owned())
        }),
    };
    let title = format!("{} — factored-neus asset", asset.display());
    let served = Arc::new(Served {
        page: viewer_html(&title, &sources).into_bytes(),
        asset: asset.clone(),
        has_light,
        user_light,
    });
    let listener = TcpListener::bind(("127.0.0.1", args.port))
        .with_context(|| format!("cannot listen on 127.0.0.1:{}", args.port))?;
    let port = listener.local_addr()?.port();
    println!(
        "viewer of {} at http://127.0.0.1:{port}/ (Ctrl-C stops; {} opens without a server)",
        asset.display(),
        asset.join(AssetLayout::VIEWER).display()
    );
    std::io::stdout().flush()?;
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        let served = Arc::clone(&served);
        std::thread::spawn(move || {
            if let Err(e) = answer(stream, &served) {
                tracing::warn!("viewer request: {e:#}");
            }
        });
    }
    Ok(())
}

/// Answers one GET request (a page, a file or 404) and closes the connection.
fn answer(stream: TcpStream, served: &Served) -> Result<()> {
    let mut reader = BufReader::new(stream);
    let mut request = String::new();
    reader.read_line(&mut request)?;
    // The headers are read and dropped: nothing in them changes the answer.
    let mut header = String::new();
    while reader.read_line(&mut header)? > 2 {
        header.clear();
    }
    let mut stream = reader.into_inner();
    let mut parts = request.split_whitespace();
    let (method, target) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let path = target.split('?').next().unwrap_or("");
    let body: Option<(&str, Vec<u8>)> = match (method, path) {
        ("GET", "/" | "/index.html") => Some(("text/html; charset=utf-8", served.page.clone())),
        ("GET", "/model.glb") => Some((
            "model/gltf-binary",
            std::fs::read(served.asset.join(AssetLayout::GLB))?,
        )),
        ("GET", "/environment.hdr") if served.has_light => Some((
            "image/vnd.radiance",
            std::fs::read(served.asset.join(AssetLayout::ENVIRONMENT))?,
        )),
        ("GET", p) => match &served.user_light {
            Some((name, file)) if p.strip_prefix('/') == Some(name.as_str()) => {
                Some(("application/octet-stream", std::fs::read(file)?))
            }
            _ => None,
        },
        _ => None,
    };
    match body {
        Some((mime, bytes)) => {
            write!(
                stream,
                "HTTP/1.1 200 OK\r\nContent-Type: {mime}\r\nContent-Length: {}\r\n\
                 Cache-Control: no-store\r\nConnection: close\r\n\r\n",
                bytes.len()
            )?;
            stream.write_all(&bytes)?;
        }
        None => {
            let text = b"not found\n";
            write!(
                stream,
                "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain\r\nContent-Length: {}\r\n\
                 Connection: close\r\n\r\n",
                text.len()
            )?;
            stream.write_all(text)?;
        }
    }
    stream.flush()?;
    Ok(())
}
