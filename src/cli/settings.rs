//! Render settings, and reading them from POV-Ray's command-line switches and INI files.
//!
//! Both the POV-Ray-style command line (`whitted +Iscene.pov +W640 +H480 +A0.3`) and `whitted render`
//! produce one [`Settings`]; everything after that is shared, so the two give identical images.
//! Options are applied in the order given, later ones overriding earlier ones, as POV-Ray does.

use std::fmt;
use std::path::{Path, PathBuf};

/// Output file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputType {
    Png,
    Exr,
}

/// A region bound as POV-Ray takes it: a pixel number (1-based) or a fraction of the image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    Pixel(u32),
    Fraction(f64),
}

impl Bound {
    /// Resolves to a 0-based pixel index for an image `size` pixels long; `end` bounds are inclusive.
    pub fn resolve(self, size: u32) -> u32 {
        let v = match self {
            Bound::Pixel(p) => p.saturating_sub(1),
            // POV-Ray truncates: `int(width * fraction) - 1`.
            Bound::Fraction(f) => ((f.clamp(0.0, 1.0) * size as f64) as u32).saturating_sub(1),
        };
        v.min(size.saturating_sub(1))
    }

    fn resolve_start(self, size: u32) -> u32 {
        match self {
            Bound::Pixel(p) => p.saturating_sub(1).min(size.saturating_sub(1)),
            Bound::Fraction(f) => {
                ((f.clamp(0.0, 1.0) * size as f64) as u32).min(size.saturating_sub(1))
            }
        }
    }
}

/// Everything a render run needs to know, with POV-Ray's defaults (as a stock installation).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub input: Option<PathBuf>,
    pub output: Option<PathBuf>,
    /// `-F`: write no file.
    pub no_output: bool,
    pub width: u32,
    pub height: u32,
    pub antialias: bool,
    pub aa_threshold: f64,
    pub aa_method: u32,
    pub aa_depth: u32,
    pub jitter: bool,
    pub jitter_amount: f64,
    pub aa_gamma: f64,
    /// whitted's Sobol sampling mode: samples per pixel (`Sobol_Samples=`; `None`: POV-Ray's sampling).
    pub sobol_samples: Option<u32>,
    /// Sobol mode: per-pixel target error (`Target_Error=`).
    pub target_error: Option<f64>,
    /// Sobol mode: scramble seed (`Sobol_Seed=`).
    pub sobol_seed: u32,
    pub library_paths: Vec<PathBuf>,
    pub output_type: OutputType,
    pub bits_per_color: u8,
    pub alpha: bool,
    pub declares: Vec<(String, f64)>,
    pub version: Option<f64>,
    pub quality: u32,
    pub threads: Option<usize>,
    pub initial_frame: i64,
    pub final_frame: i64,
    pub initial_clock: f64,
    pub final_clock: f64,
    pub cyclic: bool,
    pub subset_start: Option<i64>,
    pub subset_end: Option<i64>,
    /// `+K` / `Clock=`: the clock of a single (non-animated) render.
    pub clock: f64,
    pub start_row: Option<Bound>,
    pub end_row: Option<Bound>,
    pub start_col: Option<Bound>,
    pub end_col: Option<Bound>,
    /// `File_Gamma`: None = sRGB (POV-Ray's default here), Some(g) = power law (1.0 = linear).
    pub file_gamma: Option<f64>,
    pub remove_bounds: bool,
    pub show_progress: Option<bool>,
    pub stats: bool,
    /// `+GD`-style stream switches: whether debug / warning output is shown.
    pub debug_stream: bool,
    pub warning_stream: bool,
    /// Render even when the scene uses unsupported features (they are skipped with a warning).
    pub allow_unsupported: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            input: None,
            output: None,
            no_output: false,
            width: 800,
            height: 600,
            antialias: false,
            aa_threshold: 0.3,
            aa_method: 1,
            aa_depth: 3,
            jitter: true,
            jitter_amount: 1.0,
            aa_gamma: 2.5,
            sobol_samples: None,
            target_error: None,
            sobol_seed: 0,
            library_paths: Vec::new(),
            output_type: OutputType::Png,
            bits_per_color: 8,
            alpha: false,
            declares: Vec::new(),
            version: None,
            quality: 9,
            threads: None,
            initial_frame: 1,
            final_frame: 1,
            initial_clock: 0.0,
            final_clock: 1.0,
            cyclic: false,
            subset_start: None,
            subset_end: None,
            clock: 0.0,
            start_row: None,
            end_row: None,
            start_col: None,
            end_col: None,
            file_gamma: None,
            remove_bounds: true,
            show_progress: None,
            stats: false,
            debug_stream: true,
            warning_stream: true,
            allow_unsupported: false,
        }
    }
}

/// A problem with a switch or INI line, naming it.
#[derive(Debug, Clone, PartialEq)]
pub struct SettingsError {
    pub message: String,
}

impl fmt::Display for SettingsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SettingsError {}

/// The largest image rendered (16384², about 6 GiB of pixel buffers).
pub const MAX_IMAGE_PIXELS: u64 = 1 << 28;

fn err(message: impl Into<String>) -> SettingsError {
    SettingsError {
        message: message.into(),
    }
}

/// One animation frame to render.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub number: i64,
    pub clock: f64,
    pub clock_delta: f64,
    pub output: Option<PathBuf>,
}

impl Settings {
    /// Whether the settings describe an animation (more than one frame).
    pub fn is_animation(&self) -> bool {
        self.final_frame > self.initial_frame
    }

    /// The region as 0-based inclusive pixel bounds `(x0, y0, x1, y1)`, or None for the whole image.
    pub fn region(&self) -> Option<(u32, u32, u32, u32)> {
        if self.start_row.is_none()
            && self.end_row.is_none()
            && self.start_col.is_none()
            && self.end_col.is_none()
        {
            return None;
        }
        let x0 = self.start_col.map_or(0, |b| b.resolve_start(self.width));
        let y0 = self.start_row.map_or(0, |b| b.resolve_start(self.height));
        let x1 = self
            .end_col
            .map_or(self.width - 1, |b| b.resolve(self.width))
            .max(x0);
        let y1 = self
            .end_row
            .map_or(self.height - 1, |b| b.resolve(self.height))
            .max(y0);
        Some((x0, y0, x1, y1))
    }

    /// The image must fit in memory: a clear error instead of an allocation abort for sizes like
    /// `+W100000 +H100000` (whose pixels alone would take 149 GiB).
    pub fn check_size(&self) -> Result<(), SettingsError> {
        if self.width == 0 || self.height == 0 {
            return Err(err(format!(
                "the image must be at least 1x1 pixels, not {}x{}",
                self.width, self.height
            )));
        }
        let pixels = u64::from(self.width) * u64::from(self.height);
        if pixels > MAX_IMAGE_PIXELS {
            // Linear RGBA f32 while rendering, plus the encoded output.
            let gib = pixels as f64 * 24.0 / f64::from(1u32 << 30);
            return Err(err(format!(
                "an image of {}x{} pixels would need about {gib:.0} GiB; at most {MAX_IMAGE_PIXELS} \
                 pixels (16384x16384) are supported",
                self.width, self.height
            )));
        }
        Ok(())
    }

    /// POV-Ray's check of the region: a start or end beyond the image is an error.
    pub fn check_region(&self) -> Result<(), SettingsError> {
        let beyond = |b: Option<Bound>, size: u32| matches!(b, Some(Bound::Pixel(p)) if p > size);
        if beyond(self.start_col, self.width) || beyond(self.start_row, self.height) {
            return Err(err(format!(
                "invalid start column or row: the image is {}x{}",
                self.width, self.height
            )));
        }
        if beyond(self.end_col, self.width) || beyond(self.end_row, self.height) {
            return Err(err(format!(
                "invalid end column or row: the image is {}x{}",
                self.width, self.height
            )));
        }
        Ok(())
    }

    /// The output path for a non-animated render: the given one, or the scene's name with the
    /// format's extension, in the current directory (as POV-Ray names it).
    pub fn output_path(&self) -> Option<PathBuf> {
        if self.no_output {
            return None;
        }
        let ext = match self.output_type {
            OutputType::Png => "png",
            OutputType::Exr => "exr",
        };
        match &self.output {
            Some(p) if p.is_dir() || p.to_string_lossy().ends_with('/') => {
                Some(p.join(format!("{}.{}", self.scene_stem(), ext)))
            }
            Some(p) if p.extension().is_none() => Some(p.with_extension(ext)),
            Some(p) => Some(p.clone()),
            None => Some(PathBuf::from(format!("{}.{}", self.scene_stem(), ext))),
        }
    }

    fn scene_stem(&self) -> String {
        self.input
            .as_deref()
            .and_then(Path::file_stem)
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "whitted".to_string())
    }

    /// The frames to render, with POV-Ray's clock formula and frame-numbered output names
    /// (`scene01.png` ... with as many digits as the final frame number has).
    pub fn frames(&self) -> Vec<Frame> {
        if !self.is_animation() {
            return vec![Frame {
                number: 0,
                clock: self.clock,
                clock_delta: 0.0,
                output: self.output_path(),
            }];
        }
        let (f0, f1) = (self.initial_frame, self.final_frame);
        let span = if self.cyclic {
            (f1 - f0 + 1) as f64
        } else {
            (f1 - f0) as f64
        };
        let delta = (self.final_clock - self.initial_clock) / span;
        let digits = f1.abs().to_string().len();
        let first = self.subset_start.unwrap_or(f0).max(f0);
        let last = self.subset_end.unwrap_or(f1).min(f1);
        (first..=last)
            .map(|n| {
                let clock = self.initial_clock + delta * (n - f0) as f64;
                let output = self.output_path().map(|p| number_path(&p, n, digits));
                Frame {
                    number: n,
                    clock,
                    clock_delta: delta,
                    output,
                }
            })
            .collect()
    }
}

/// `dir/name.png` → `dir/name07.png` for frame 7 with 2 digits.
fn number_path(p: &Path, n: i64, digits: usize) -> PathBuf {
    let stem = p
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = p
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    p.with_file_name(format!("{stem}{n:0digits$}{ext}"))
}

fn parse_bool(v: &str) -> Option<bool> {
    match v.trim().to_ascii_lowercase().as_str() {
        "on" | "true" | "yes" | "1" => Some(true),
        "off" | "false" | "no" | "0" => Some(false),
        _ => None,
    }
}

fn num<T: std::str::FromStr>(what: &str, v: &str) -> Result<T, SettingsError> {
    v.trim()
        .parse::<T>()
        .map_err(|_| err(format!("{what}: `{v}` is not a valid number")))
}

/// An image width or height: POV-Ray refuses 0 (`+W0` does not parse, `Height=0` fails before
/// rendering), and so do we, rather than rendering one pixel.
pub(super) fn image_size(what: &str, n: u32) -> Result<u32, SettingsError> {
    if n == 0 {
        return Err(err(format!(
            "{what}: the image size must be at least 1 pixel, not 0"
        )));
    }
    Ok(n)
}

/// A region bound as POV-Ray 3.7 reads it: a start in [0, 1) or an end in [0, 1] is a fraction of
/// the image (so `+EC1` is the last column, `+SC1` the first), anything else a 1-based pixel number
/// (truncated).
fn bound(what: &str, v: &str, end: bool) -> Result<Bound, SettingsError> {
    let f: f64 = num(what, v)?;
    if f < 0.0 || !f.is_finite() {
        return Err(err(format!("{what}: `{v}` must not be negative")));
    }
    if f < 1.0 || (end && f == 1.0) {
        Ok(Bound::Fraction(f))
    } else {
        Ok(Bound::Pixel(f as u32))
    }
}

impl Settings {
    /// Applies one POV-Ray switch (`+W640`, `-A`, `+A0.3`, `+Iscene.pov`, ...). `+` turns on, `-` off.
    pub fn apply_switch(&mut self, arg: &str) -> Result<(), SettingsError> {
        let on = arg.starts_with('+');
        let body = &arg[1..];
        let upper = body.to_ascii_uppercase();
        // Longest switch names first, so that `+AM2` is not read as `+A` with "M2".
        let table: &[&str] = &[
            "KFI", "KFF", "KI", "KF", "KC", "SF", "EF", "SR", "ER", "SC", "EC", "FN", "FE", "FT",
            "FP", "FS", "AM", "UA", "UR", "MV", "WT", "GA", "GD", "GF", "GR", "GS", "GW", "SP",
            "EP", "BS", "A", "R", "J", "W", "H", "I", "O", "L", "Q", "K", "D", "V", "P", "X", "F",
            "C",
        ];
        let Some(name) = table.iter().find(|n| upper.starts_with(*n)) else {
            return Err(err(format!("unknown switch `{arg}`")));
        };
        let v = &body[name.len()..];
        let has = !v.is_empty();
        match *name {
            "W" => self.width = image_size(arg, num::<u32>(arg, v)?)?,
            "H" => self.height = image_size(arg, num::<u32>(arg, v)?)?,
            "I" => self.input = Some(PathBuf::from(v)),
            "O" => {
                if v == "-" {
                    return Err(err(format!(
                        "`{arg}`: writing the image to standard output is not supported"
                    )));
                }
                self.output = Some(PathBuf::from(v));
                self.no_output = false;
            }
            "L" => self.library_paths.push(PathBuf::from(v)),
            "A" => {
                self.antialias = on;
                if has {
                    self.aa_threshold = num::<f64>(arg, v)?.clamp(0.0, 1.0);
                }
            }
            "AM" => self.aa_method = num::<u32>(arg, v)?.clamp(1, 2),
            "R" => self.aa_depth = num::<u32>(arg, v)?.clamp(1, 9),
            "J" => {
                self.jitter = on;
                if has {
                    self.jitter_amount = num::<f64>(arg, v)?.clamp(0.0, 1.0);
                }
            }
            "FN" => {
                self.output_type = OutputType::Png;
                self.no_output = !on;
                if has {
                    let bits: u8 = num(arg, v)?;
                    if !(bits == 8 || bits == 16 || (5..=16).contains(&bits)) {
                        return Err(err(format!("`{arg}`: PNG bit depth must be 5 to 16")));
                    }
                    self.bits_per_color = if bits > 8 { 16 } else { 8 };
                }
            }
            "FE" => {
                self.output_type = OutputType::Exr;
                self.no_output = !on;
            }
            "FT" | "FP" | "FS" => {
                return Err(err(format!(
                    "`{arg}`: only PNG (+FN) and OpenEXR (+FE) output are supported"
                )));
            }
            "F" => {
                if on {
                    return Err(err(format!(
                        "`{arg}`: give the output type, +FN (PNG) or +FE (OpenEXR)"
                    )));
                }
                self.no_output = true;
            }
            "UA" => self.alpha = on,
            "UR" => self.remove_bounds = on,
            "MV" => self.version = Some(num(arg, v)?),
            "Q" => self.quality = num::<u32>(arg, v)?.min(9),
            "WT" => self.threads = Some(num::<usize>(arg, v)?.max(1)),
            "KFI" => self.initial_frame = num(arg, v)?,
            "KFF" => self.final_frame = num(arg, v)?,
            "KI" => self.initial_clock = num(arg, v)?,
            "KF" => self.final_clock = num(arg, v)?,
            "KC" => self.cyclic = on,
            "K" => self.clock = num(arg, v)?,
            "SF" => self.subset_start = Some(num(arg, v)?),
            "EF" => self.subset_end = Some(num(arg, v)?),
            "SR" => self.start_row = Some(bound(arg, v, false)?),
            "ER" => self.end_row = Some(bound(arg, v, true)?),
            "SC" => self.start_col = Some(bound(arg, v, false)?),
            "EC" => self.end_col = Some(bound(arg, v, true)?),
            "GA" => {
                self.debug_stream = on;
                self.warning_stream = on;
            }
            "GD" => self.debug_stream = on,
            "GW" => self.warning_stream = on,
            "GS" => self.stats = on,
            // Fatal/render streams are always shown; display, verbose, pause and exit-on-key have no
            // effect on the image, so they are accepted and ignored. Block size and mosaic preview too.
            "GF" | "GR" | "D" | "V" | "P" | "X" | "SP" | "EP" | "BS" => {}
            "C" => {
                return Err(err(format!(
                    "`{arg}`: continuing an interrupted render is not supported"
                )));
            }
            _ => return Err(err(format!("unknown switch `{arg}`"))),
        }
        Ok(())
    }

    /// Applies one INI key (`Width=640`). Keys are case-insensitive, as in POV-Ray.
    pub fn apply_ini_key(&mut self, key: &str, value: &str) -> Result<(), SettingsError> {
        let k = key.trim().to_ascii_lowercase();
        let v = value.trim().trim_matches('"');
        let what = key.trim();
        let b = |v: &str| parse_bool(v).ok_or_else(|| err(format!("{what}: `{v}` is not on/off")));
        match k.as_str() {
            "input_file_name" => self.input = Some(PathBuf::from(v)),
            "output_file_name" => self.output = Some(PathBuf::from(v)),
            "width" => self.width = image_size(what, num::<u32>(what, v)?)?,
            "height" => self.height = image_size(what, num::<u32>(what, v)?)?,
            "antialias" => self.antialias = b(v)?,
            "antialias_threshold" => self.aa_threshold = num::<f64>(what, v)?.clamp(0.0, 1.0),
            "sampling_method" => self.aa_method = num::<u32>(what, v)?.clamp(1, 2),
            "antialias_depth" => self.aa_depth = num::<u32>(what, v)?.clamp(1, 9),
            "jitter" => self.jitter = b(v)?,
            "sobol_samples" => self.sobol_samples = Some(num::<u32>(what, v)?.clamp(1, 65536)),
            "target_error" => self.target_error = Some(num::<f64>(what, v)?.max(0.0)),
            "sobol_seed" => self.sobol_seed = num::<u32>(what, v)?,
            "jitter_amount" => self.jitter_amount = num::<f64>(what, v)?.clamp(0.0, 1.0),
            "antialias_gamma" => self.aa_gamma = num(what, v)?,
            "library_path" => self.library_paths.push(PathBuf::from(v)),
            "output_to_file" => self.no_output = !b(v)?,
            "output_file_type" => match v.to_ascii_uppercase().as_str() {
                "N" => self.output_type = OutputType::Png,
                "E" => self.output_type = OutputType::Exr,
                _ => {
                    return Err(err(format!(
                        "{what}={v}: only N (PNG) and E (OpenEXR) are supported"
                    )));
                }
            },
            "bits_per_color" => {
                let bits: u8 = num(what, v)?;
                self.bits_per_color = if bits > 8 { 16 } else { 8 };
            }
            "output_alpha" => self.alpha = b(v)?,
            "declare" => {
                let (name, val) = v
                    .split_once('=')
                    .ok_or_else(|| err(format!("Declare={v}: expected Name=Value")))?;
                self.declares
                    .push((name.trim().to_string(), num(what, val)?));
            }
            "version" => self.version = Some(num(what, v)?),
            "quality" => self.quality = num::<u32>(what, v)?.min(9),
            "work_threads" => self.threads = Some(num::<usize>(what, v)?.max(1)),
            "initial_frame" => self.initial_frame = num(what, v)?,
            "final_frame" => self.final_frame = num(what, v)?,
            "initial_clock" => self.initial_clock = num(what, v)?,
            "final_clock" => self.final_clock = num(what, v)?,
            "cyclic_animation" => self.cyclic = b(v)?,
            "subset_start_frame" => self.subset_start = Some(num(what, v)?),
            "subset_end_frame" => self.subset_end = Some(num(what, v)?),
            "clock" => self.clock = num(what, v)?,
            "start_row" => self.start_row = Some(bound(what, v, false)?),
            "end_row" => self.end_row = Some(bound(what, v, true)?),
            "start_column" => self.start_col = Some(bound(what, v, false)?),
            "end_column" => self.end_col = Some(bound(what, v, true)?),
            "file_gamma" => {
                self.file_gamma = if v.eq_ignore_ascii_case("srgb") {
                    None
                } else {
                    Some(num(what, v)?)
                }
            }
            "remove_bounds" => self.remove_bounds = b(v)?,
            "debug_console" => self.debug_stream = b(v)?,
            "warning_console" => self.warning_stream = b(v)?,
            "all_console" => {
                self.debug_stream = b(v)?;
                self.warning_stream = self.debug_stream;
            }
            "display" | "verbose" | "pause_when_done" | "test_abort" | "test_abort_count"
            | "display_gamma" | "render_console" | "statistic_console" | "fatal_console"
            | "render_block_size" | "preview_start_size" | "preview_end_size" | "draw_vistas"
            | "bounding" | "bounding_threshold" | "split_unions" => {}
            _ => return Err(err(format!("unknown or unsupported INI key `{what}`"))),
        }
        Ok(())
    }

    /// Reads an INI file: `Key=Value` lines, `;` comments, switches on their own, and `[Section]`s. Only the
    /// lines outside sections and inside `section` (if given) apply, as with POV-Ray's `file.ini[Section]`.
    pub fn apply_ini_file(
        &mut self,
        path: &Path,
        section: Option<&str>,
    ) -> Result<(), SettingsError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| err(format!("cannot read {}: {e}", path.display())))?;
        let base = path.parent().unwrap_or(Path::new(""));
        let mut active = true;
        for (i, raw) in text.lines().enumerate() {
            let line = raw.split(';').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let at = |e: SettingsError| err(format!("{}:{}: {}", path.display(), i + 1, e.message));
            if let Some(rest) = line.strip_prefix('[') {
                let name = rest.trim_end_matches(']').trim();
                active = section.is_some_and(|s| s.eq_ignore_ascii_case(name));
                continue;
            }
            if !active {
                continue;
            }
            if line.starts_with('+') || line.starts_with('-') {
                for sw in line.split_whitespace() {
                    self.apply_switch(sw).map_err(at)?;
                }
            } else if let Some((k, v)) = line.split_once('=') {
                self.apply_ini_key(k, v).map_err(at)?;
                // Relative input paths in an INI are relative to the INI's folder.
                if k.trim().eq_ignore_ascii_case("input_file_name")
                    && let Some(p) = &self.input
                    && p.is_relative()
                    && !p.exists()
                    && base.join(p).exists()
                {
                    self.input = Some(base.join(p));
                }
            } else {
                self.apply_plain_arg(line).map_err(at)?;
            }
        }
        Ok(())
    }

    /// A bare argument: a scene file, an INI file (optionally `file.ini[Section]`), or `Key=Value`.
    pub fn apply_plain_arg(&mut self, arg: &str) -> Result<(), SettingsError> {
        if let Some((k, v)) = arg.split_once('=')
            && !k.contains('/')
            && !k.contains('.')
        {
            return self.apply_ini_key(k, v);
        }
        let (file, section) = match arg.find('[') {
            Some(i) if arg.ends_with(']') => (&arg[..i], Some(&arg[i + 1..arg.len() - 1])),
            _ => (arg, None),
        };
        if file.to_ascii_lowercase().ends_with(".ini") {
            self.apply_ini_file(Path::new(file), section)
        } else {
            self.input = Some(PathBuf::from(file));
            Ok(())
        }
    }

    /// Applies POV-Ray-style arguments in order.
    pub fn from_povray_args<I: IntoIterator<Item = S>, S: AsRef<str>>(
        args: I,
    ) -> Result<Settings, SettingsError> {
        let mut s = Settings::default();
        for a in args {
            let a = a.as_ref();
            if (a.starts_with('+') || a.starts_with('-')) && a.len() > 1 {
                s.apply_switch(a)?;
            } else {
                s.apply_plain_arg(a)?;
            }
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switches_follow_povray() {
        let s = Settings::from_povray_args([
            "+Iscene.pov",
            "+Oout.png",
            "+W640",
            "+H480",
            "+A0.3",
            "+R3",
            "+AM2",
        ])
        .unwrap();
        assert_eq!(s.input, Some(PathBuf::from("scene.pov")));
        assert_eq!((s.width, s.height), (640, 480));
        assert!(s.antialias);
        assert_eq!(s.aa_threshold, 0.3);
        assert_eq!(s.aa_method, 2);
        // -A0.3 sets the threshold but turns anti-aliasing off (reference §6.1).
        let s = Settings::from_povray_args(["-A0.2"]).unwrap();
        assert!(!s.antialias);
        assert_eq!(s.aa_threshold, 0.2);
    }

    #[test]
    fn later_options_win() {
        let s = Settings::from_povray_args(["+W100", "Width=200", "+W300"]).unwrap();
        assert_eq!(s.width, 300);
    }

    #[test]
    fn zero_image_size_is_an_error() {
        for args in [["+W0"], ["+H0"], ["Width=0"], ["Height=0"]] {
            let e = Settings::from_povray_args(args).unwrap_err();
            assert!(e.message.contains("at least 1 pixel"), "{}", e.message);
        }
        assert_eq!(Settings::from_povray_args(["+W1"]).unwrap().width, 1);
    }

    #[test]
    fn unknown_switch_is_named() {
        let e = Settings::from_povray_args(["+Zfoo"]).unwrap_err();
        assert!(e.message.contains("+Zfoo"), "{}", e.message);
        let e = Settings::from_povray_args(["Frobnicate=1"]).unwrap_err();
        assert!(e.message.contains("Frobnicate"), "{}", e.message);
    }

    #[test]
    fn animation_frames_are_numbered_and_clocked() {
        let s = Settings::from_povray_args(["+Ia.pov", "+KFI1", "+KFF10", "+KI0", "+KF1"]).unwrap();
        let f = s.frames();
        assert_eq!(f.len(), 10);
        assert_eq!(f[0].output, Some(PathBuf::from("a01.png")));
        assert_eq!(f[9].output, Some(PathBuf::from("a10.png")));
        assert_eq!(f[0].clock, 0.0);
        assert!((f[9].clock - 1.0).abs() < 1e-12);
        // Cyclic animation divides by the frame count, so the last frame stops short of final_clock.
        let s = Settings::from_povray_args(["+Ia.pov", "+KFI1", "+KFF4", "+KC"]).unwrap();
        assert!((s.frames()[3].clock - 0.75).abs() < 1e-12);
        let s = Settings::from_povray_args(["+Ia.pov", "+KFF10", "+SF3", "+EF4"]).unwrap();
        assert_eq!(
            s.frames().iter().map(|f| f.number).collect::<Vec<_>>(),
            vec![3, 4]
        );
    }

    #[test]
    fn regions_take_pixels_or_fractions() {
        let s = Settings::from_povray_args(["+W100", "+H50", "+SR11", "+ER20", "+SC0.5", "+EC1.0"])
            .unwrap();
        assert_eq!(s.region(), Some((50, 10, 99, 19)));
        // POV-Ray 3.7's rule: an end of 1 is the whole image, a start of 1 the first pixel; fractions
        // are truncated (int(W * f) - 1).
        let s = Settings::from_povray_args(["+W100", "+H50", "+SR1", "+ER1", "+SC0", "+EC0.335"])
            .unwrap();
        assert_eq!(s.region(), Some((0, 0, 32, 49)));
        let s = Settings::from_povray_args(["+W100", "+H50", "+SC101"]).unwrap();
        assert!(
            s.check_region()
                .unwrap_err()
                .message
                .contains("start column")
        );
    }

    #[test]
    fn ini_sections() {
        let dir = std::env::temp_dir().join(format!("whitted-ini-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ini = dir.join("t.ini");
        std::fs::write(
            &ini,
            "Width=320 ; comment\nHeight=240\n+A0.1\n[Big]\nWidth=1024\n",
        )
        .unwrap();
        let s = Settings::from_povray_args([ini.to_str().unwrap()]).unwrap();
        assert_eq!((s.width, s.height), (320, 240));
        assert!(s.antialias);
        let s = Settings::from_povray_args([format!("{}[Big]", ini.display())]).unwrap();
        assert_eq!(s.width, 1024);
        std::fs::remove_dir_all(&dir).ok();
    }
}
