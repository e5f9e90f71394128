//! Animation files: a GIF that loops forever (the `gif` crate, one
//! quantised palette per frame; its delays are whole centiseconds, so they
//! alternate to keep the frame times true on average, e.g. 3, 3, 4 cs at
//! 30 fps: [`gif_delays_cs`]; GIF cannot show over [`GIF_MAX_FPS`] fps) or an H.264 MP4
//! made by piping raw RGB frames into `ffmpeg`
//! (`-f rawvideo -pix_fmt rgb24 … -c:v libx264 -pix_fmt yuv420p`). Both
//! write to a temporary file beside the target and rename it when complete.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// The fix named when `ffmpeg` is missing.
pub const FFMPEG_FIX: &str = "MP4 output needs `ffmpeg` on PATH: install it (Debian/Ubuntu: `apt-get install ffmpeg`, macOS: `brew install ffmpeg`) or write a .gif instead";

fn temp_beside(path: &Path, ext: &str) -> anyhow::Result<tempfile::NamedTempFile> {
    crate::atomic_file::temp_beside(path, ".wishbone-", &format!(".part.{ext}")).map_err(|e| {
        let dir = crate::atomic_file::folder_of(path);
        anyhow::anyhow!("{}: cannot write there: {e}", dir.display())
    })
}

/// The most frames per second a GIF shows: delays are whole centiseconds,
/// and browsers slow delays under 2 cs down to 10 cs.
pub const GIF_MAX_FPS: f64 = 50.0;

/// The delay of frame `k` at `fps`, cs: frame k starts at round(100 k / fps)
/// cs, so the delays alternate and their sum stays within ½ cs of the time
/// the frames stand for.
pub fn gif_delay_cs(k: usize, fps: f64) -> u16 {
    let start = |k: usize| (100.0 * k as f64 / fps).round();
    (start(k + 1) - start(k)).max(1.0) as u16
}

/// The delays of the first `n` frames at `fps`, cs.
pub fn gif_delays_cs(n: usize, fps: f64) -> Vec<u16> {
    (0..n).map(|k| gif_delay_cs(k, fps)).collect()
}

/// A GIF being written.
pub struct Gif {
    encoder: gif::Encoder<std::io::BufWriter<std::fs::File>>,
    file: tempfile::TempPath,
    target: PathBuf,
    size: (u16, u16),
    fps: f64,
    frames: usize,
}

impl Gif {
    /// Starts `path` for frames of `size` at `fps` (at most [`GIF_MAX_FPS`]).
    pub fn create(path: &Path, size: (u32, u32), fps: f64) -> anyhow::Result<Gif> {
        if fps > GIF_MAX_FPS {
            anyhow::bail!(
                "a GIF cannot play {fps} fps: its frame delays are whole centiseconds and \
                 browsers slow delays under 2 cs to 10 cs; use --fps {GIF_MAX_FPS} or less, or write an .mp4"
            );
        }
        let tmp = temp_beside(path, "gif")?;
        let (file, tmp_path) = tmp.into_parts();
        let size = (size.0 as u16, size.1 as u16);
        let mut encoder = gif::Encoder::new(std::io::BufWriter::new(file), size.0, size.1, &[])?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        Ok(Gif {
            encoder,
            file: tmp_path,
            target: path.to_path_buf(),
            size,
            fps,
            frames: 0,
        })
    }

    /// Appends one RGB frame.
    pub fn push(&mut self, rgb: &[u8]) -> anyhow::Result<()> {
        let mut f = gif::Frame::from_rgb_speed(self.size.0, self.size.1, rgb, 10);
        f.delay = gif_delay_cs(self.frames, self.fps);
        self.frames += 1;
        self.encoder.write_frame(&f)?;
        Ok(())
    }

    /// Finishes and renames the file into place.
    pub fn finish(self) -> anyhow::Result<PathBuf> {
        let mut w = self.encoder.into_inner()?;
        w.flush()?;
        drop(w);
        self.file
            .persist(&self.target)
            .map_err(|e| anyhow::anyhow!("--out: {}: {e}", self.target.display()))?;
        crate::figures::output::readable(&self.target)?;
        Ok(self.target)
    }
}

/// An MP4 being written by `ffmpeg`.
pub struct Mp4 {
    child: Child,
    file: tempfile::TempPath,
    target: PathBuf,
}

impl Mp4 {
    /// Starts `ffmpeg` writing `path` from frames of `size` at `fps`.
    pub fn create(path: &Path, size: (u32, u32), fps: f64) -> anyhow::Result<Mp4> {
        if size.0 % 2 == 1 || size.1 % 2 == 1 {
            anyhow::bail!(
                "an MP4 (H.264, yuv420p) needs an even --size, got {}x{}",
                size.0,
                size.1
            );
        }
        let file = temp_beside(path, "mp4")?.into_temp_path();
        let child = Command::new("ffmpeg")
            .args([
                "-y",
                "-loglevel",
                "error",
                "-f",
                "rawvideo",
                "-pix_fmt",
                "rgb24",
            ])
            .args([
                "-s",
                &format!("{}x{}", size.0, size.1),
                "-r",
                &format!("{fps}"),
                "-i",
                "-",
            ])
            .args([
                "-c:v",
                "libx264",
                "-pix_fmt",
                "yuv420p",
                "-movflags",
                "+faststart",
                "-f",
                "mp4",
            ])
            .arg(file.as_os_str())
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::NotFound => anyhow::anyhow!("{FFMPEG_FIX}"),
                _ => anyhow::anyhow!("cannot start ffmpeg: {e}"),
            })?;
        Ok(Mp4 {
            child,
            file,
            target: path.to_path_buf(),
        })
    }

    /// Appends one RGB frame.
    pub fn push(&mut self, rgb: &[u8]) -> anyhow::Result<()> {
        let stdin = self.child.stdin.as_mut().expect("piped stdin");
        stdin
            .write_all(rgb)
            .map_err(|e| anyhow::anyhow!("ffmpeg stopped reading frames: {e}"))
    }

    /// Waits for `ffmpeg` and renames the file into place.
    pub fn finish(mut self) -> anyhow::Result<PathBuf> {
        drop(self.child.stdin.take());
        let out = self.child.wait_with_output()?;
        if !out.status.success() {
            anyhow::bail!(
                "ffmpeg failed ({}): {}",
                out.status,
                String::from_utf8_lossy(&out.stderr).trim()
            );
        }
        self.file
            .persist(&self.target)
            .map_err(|e| anyhow::anyhow!("--out: {}: {e}", self.target.display()))?;
        crate::figures::output::readable(&self.target)?;
        Ok(self.target)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 30 fps alternates 3 and 4 cs, 33⅓ ms a frame on average; 25 fps is
    /// 4 cs every frame; 50 fps 2 cs.
    #[test]
    fn gif_delays_average_the_frame_time() {
        let d = gif_delays_cs(30, 30.0);
        assert!(d.iter().all(|&c| c == 3 || c == 4), "{d:?}");
        assert_eq!(d.iter().map(|&c| c as u32).sum::<u32>(), 100);
        assert!(gif_delays_cs(10, 25.0).iter().all(|&c| c == 4));
        assert!(gif_delays_cs(10, 50.0).iter().all(|&c| c == 2));
        for fps in [7.0, 12.0, 24.0, 29.97, 30.0, 48.0] {
            for n in [1usize, 5, 17, 100] {
                let sum: f64 = gif_delays_cs(n, fps).iter().map(|&c| c as f64).sum();
                assert!(
                    (sum - 100.0 * n as f64 / fps).abs() <= 0.5,
                    "{fps} fps, {n}: {sum}"
                );
            }
        }
    }
}
