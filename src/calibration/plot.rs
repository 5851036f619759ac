//! PNG figures of the report: six panels (one per joint) of time series with optional
//! horizontal limit lines, or of histograms. Drawn with plotters' bitmap backend into memory and
//! encoded by `png`; text in the Hack font that `epaint_default_fonts` ships (registered once), so
//! no system font is needed. Without the `plots` feature the figures are left out.

/// One line of a panel: label, colour (RGB), points.
pub struct Line {
    pub label: String,
    pub color: (u8, u8, u8),
    pub points: Vec<(f64, f64)>,
}

/// One joint's panel.
pub struct Panel {
    pub title: String,
    pub lines: Vec<Line>,
    /// Horizontal lines at `+-limit` (thresholds).
    pub limit: Option<f64>,
}

/// Keep at most `max` points (every k-th), so long logs stay fast to draw.
pub fn decimate(points: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points;
    }
    let step = points.len().div_ceil(max);
    points.into_iter().step_by(step).collect()
}

#[cfg(feature = "plots")]
mod draw {
    use super::{Line, Panel};
    use plotters::prelude::*;
    use plotters::style::FontStyle;
    use std::sync::Once;

    const W: u32 = 1200;
    const H: u32 = 900;

    fn fonts() {
        static ONCE: Once = Once::new();
        ONCE.call_once(|| {
            let _ = plotters::style::register_font(
                "sans-serif",
                FontStyle::Normal,
                epaint_default_fonts::HACK_REGULAR,
            );
        });
    }

    fn encode(buf: &[u8]) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, W, H);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut w = enc.write_header().map_err(|e| e.to_string())?;
            w.write_image_data(buf).map_err(|e| e.to_string())?;
        }
        Ok(out)
    }

    fn range(lines: &[Line], limit: Option<f64>) -> ((f64, f64), (f64, f64)) {
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for l in lines {
            for &(x, y) in &l.points {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
        if let Some(t) = limit {
            y0 = y0.min(-t);
            y1 = y1.max(t);
        }
        if !x0.is_finite() {
            (x0, x1, y0, y1) = (0.0, 1.0, -1.0, 1.0);
        }
        if x1 <= x0 {
            x1 = x0 + 1.0;
        }
        let pad = ((y1 - y0) * 0.05).max(1e-6);
        ((x0, x1), (y0 - pad, y1 + pad))
    }

    type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;
    type Chart<'a, 'b> = ChartContext<
        'a,
        BitMapBackend<'b>,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >;

    /// A titled figure of six panels (3 rows, 2 columns), each drawn by `panel(i, area)`,
    /// encoded as PNG.
    fn six_panels(
        title: &str,
        mut panel: impl FnMut(usize, &Area) -> Result<(), String>,
    ) -> Result<Vec<u8>, String> {
        fonts();
        let mut buf = vec![0u8; (W * H * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (W, H)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            let root = root
                .titled(title, ("sans-serif", 20))
                .map_err(|e| e.to_string())?;
            for (i, area) in root.split_evenly((3, 2)).iter().enumerate() {
                panel(i, area)?;
            }
            root.present().map_err(|e| e.to_string())?;
        }
        encode(&buf)
    }

    /// One panel's axes: caption, ranges, mesh with axis descriptions.
    fn axes<'a, 'b>(
        area: &'a Area<'b>,
        caption: &str,
        x: std::ops::Range<f64>,
        y: std::ops::Range<f64>,
        (x_desc, y_desc): (&str, &str),
    ) -> Result<Chart<'a, 'b>, String> {
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 15))
            .margin(6)
            .x_label_area_size(30)
            .y_label_area_size(55)
            .build_cartesian_2d(x, y)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .label_style(("sans-serif", 11))
            .x_labels(6)
            .y_labels(6)
            .draw()
            .map_err(|e| e.to_string())?;
        Ok(chart)
    }

    pub fn series(
        title: &str,
        x_desc: &str,
        y_desc: &str,
        panels: &[Panel],
    ) -> Result<Vec<u8>, String> {
        six_panels(title, |i, area| {
            let Some(p) = panels.get(i) else {
                return Ok(());
            };
            let ((x0, x1), (y0, y1)) = range(&p.lines, p.limit);
            let mut chart = axes(area, &p.title, x0..x1, y0..y1, (x_desc, y_desc))?;
            for l in &p.lines {
                let c = RGBColor(l.color.0, l.color.1, l.color.2);
                chart
                    .draw_series(LineSeries::new(l.points.iter().copied(), &c))
                    .map_err(|e| e.to_string())?
                    .label(l.label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], c));
            }
            if let Some(t) = p.limit {
                for s in [-t, t] {
                    chart
                        .draw_series(LineSeries::new([(x0, s), (x1, s)], RED.stroke_width(2)))
                        .map_err(|e| e.to_string())?;
                }
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 11))
                .draw()
                .map_err(|e| e.to_string())
        })
    }

    pub fn histograms(
        title: &str,
        x_desc: &str,
        data: &[(String, Vec<f64>)],
    ) -> Result<Vec<u8>, String> {
        six_panels(title, |i, area| {
            let Some((name, v)) = data.get(i) else {
                return Ok(());
            };
            let bins = 41usize;
            let lim = v.iter().fold(1e-9f64, |a, x| a.max(x.abs()));
            let width = 2.0 * lim / bins as f64;
            let mut counts = vec![0u32; bins];
            for x in v {
                let b = (((x + lim) / width) as usize).min(bins - 1);
                counts[b] += 1;
            }
            let top = *counts.iter().max().unwrap_or(&1) as f64 * 1.05;
            let mut chart = axes(
                area,
                name,
                -lim..lim,
                0.0..top.max(1.0),
                (x_desc, "samples"),
            )?;
            chart
                .draw_series(counts.iter().enumerate().map(|(b, &c)| {
                    let x = -lim + b as f64 * width;
                    Rectangle::new([(x, 0.0), (x + width, c as f64)], BLUE.mix(0.6).filled())
                }))
                .map_err(|e| e.to_string())?;
            Ok(())
        })
    }
}

/// A six-panel time-series figure (PNG bytes), or `None` without the `plots` feature.
pub fn series(
    title: &str,
    x_desc: &str,
    y_desc: &str,
    panels: &[Panel],
) -> Result<Option<Vec<u8>>, String> {
    #[cfg(feature = "plots")]
    {
        draw::series(title, x_desc, y_desc, panels).map(Some)
    }
    #[cfg(not(feature = "plots"))]
    {
        let _ = (title, x_desc, y_desc, panels);
        Ok(None)
    }
}

/// A six-panel histogram figure (PNG bytes), or `None` without the `plots` feature.
pub fn histograms(
    title: &str,
    x_desc: &str,
    data: &[(String, Vec<f64>)],
) -> Result<Option<Vec<u8>>, String> {
    #[cfg(feature = "plots")]
    {
        draw::histograms(title, x_desc, data).map(Some)
    }
    #[cfg(not(feature = "plots"))]
    {
        let _ = (title, x_desc, data);
        Ok(None)
    }
}
