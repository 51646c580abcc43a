//! A drawing-backend adapter for high-density (HiDPI) screens: the charts are laid out in
//! logical (CSS) pixels and drawn at `ratio` physical pixels per logical pixel.
//!
//! [`Scaled`] tells plotters the logical size of the inner backend (its physical size divided by
//! the ratio) and multiplies every primitive on its way to the inner backend: coordinates, stroke
//! widths, circle radii and font sizes. Text is measured by the inner backend with the scaled
//! text style (whose box is the original style's box times the ratio, see `ScaledText`) and the
//! result divided back, so the layout in logical pixels is the same at every ratio (within a
//! pixel of rounding). With a ratio of 1 every call reaches the inner backend unchanged.
//!
//! On the page, a canvas whose pixel size is its CSS size × `devicePixelRatio` drawn through
//! `Scaled::new(canvas, devicePixelRatio)` gets the same layout as a canvas of the CSS size, with
//! sharp lines and text.

use plotters::prelude::DrawingBackend;
use plotters_backend::{
    text_anchor, BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
    FontFamily, FontStyle, FontTransform,
};

/// A backend that draws on `inner` at `ratio` physical pixels per logical pixel.
///
/// Plotters sees a backend of the logical size, `inner`'s pixel size divided by the ratio and
/// rounded to whole pixels; everything it draws is scaled by the ratio on the way to `inner`.
#[derive(Debug, Clone)]
pub struct Scaled<DB> {
    inner: DB,
    ratio: f64,
}

impl<DB: DrawingBackend> Scaled<DB> {
    /// Wraps `inner` (physical pixels) so that one logical pixel is `ratio` physical pixels
    /// (`ratio` dimensionless, physical px per logical px; 2 on a typical HiDPI screen). The
    /// ratio must be finite and greater than 0; callers validate it (the JS boundary allows 0.5
    /// to 8).
    pub fn new(inner: DB, ratio: f64) -> Self {
        Scaled { inner, ratio }
    }

    /// Physical pixels per logical pixel.
    pub fn ratio(&self) -> f64 {
        self.ratio
    }

    /// The wrapped backend.
    pub fn inner(&self) -> &DB {
        &self.inner
    }

    /// Unwraps the inner backend.
    pub fn into_inner(self) -> DB {
        self.inner
    }

    /// A logical coordinate in physical pixels, rounded.
    fn point(&self, (x, y): BackendCoord) -> BackendCoord {
        (self.length(x), self.length(y))
    }

    /// A logical length (or coordinate) in physical pixels, rounded.
    fn length(&self, v: i32) -> i32 {
        (f64::from(v) * self.ratio).round() as i32
    }

    /// A physical length in logical pixels, rounded.
    fn logical(&self, v: u32) -> u32 {
        (f64::from(v) / self.ratio).round() as u32
    }

    fn style<'a, S: BackendStyle>(&self, style: &'a S) -> ScaledStyle<'a, S> {
        ScaledStyle {
            inner: style,
            ratio: self.ratio,
        }
    }

    fn text<'a, S: BackendTextStyle>(&self, style: &'a S) -> ScaledText<'a, S> {
        ScaledText {
            inner: style,
            ratio: self.ratio,
        }
    }
}

/// A line or fill style with its stroke width scaled by the ratio.
struct ScaledStyle<'a, S> {
    inner: &'a S,
    ratio: f64,
}

impl<S: BackendStyle> BackendStyle for ScaledStyle<'_, S> {
    fn color(&self) -> BackendColor {
        self.inner.color()
    }

    fn stroke_width(&self) -> u32 {
        let w = self.inner.stroke_width();
        if w == 0 {
            return 0;
        }
        ((f64::from(w) * self.ratio).round() as u32).max(1)
    }
}

/// A text style with its font size scaled by the ratio.
struct ScaledText<'a, S> {
    inner: &'a S,
    ratio: f64,
}

impl<S: BackendTextStyle> BackendTextStyle for ScaledText<'_, S> {
    type FontError = S::FontError;

    fn color(&self) -> BackendColor {
        self.inner.color()
    }

    fn size(&self) -> f64 {
        self.inner.size() * self.ratio
    }

    fn transform(&self) -> FontTransform {
        self.inner.transform()
    }

    fn style(&self) -> FontStyle {
        self.inner.style()
    }

    fn anchor(&self) -> text_anchor::Pos {
        self.inner.anchor()
    }

    fn family(&self) -> FontFamily<'_> {
        self.inner.family()
    }

    /// The text's box as the original style measures it, times the ratio.
    ///
    /// Not a new measurement at the scaled size: on wasm32 plotters measures text in a DOM span
    /// that wraps at the viewport's width, and a caption at twice its size can exceed a
    /// viewport its original size fits, measure as two lines and push the plot down. Scaling the
    /// original box keeps the layout at any ratio the layout at ratio 1 (within rounding).
    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), Self::FontError> {
        let scale = |v: i32| (f64::from(v) * self.ratio).round() as i32;
        self.inner
            .layout_box(text)
            .map(|((x0, y0), (x1, y1))| ((scale(x0), scale(y0)), (scale(x1), scale(y1))))
    }

    /// Rasterises at the original size and draws every glyph pixel as a block of ratio × ratio
    /// pixels. Only backends that leave text to plotters' rasteriser call this; the SVG and
    /// canvas backends draw text themselves at [`size`](Self::size).
    fn draw<E, DrawFunc: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        text: &str,
        (x0, y0): BackendCoord,
        mut draw: DrawFunc,
    ) -> Result<Result<(), E>, Self::FontError> {
        let r = self.ratio;
        let block = r.ceil().max(1.0) as i32;
        self.inner.draw(text, (0, 0), |x, y, colour| {
            let (px, py) = (
                (f64::from(x) * r).round() as i32,
                (f64::from(y) * r).round() as i32,
            );
            for dy in 0..block {
                for dx in 0..block {
                    draw(x0 + px + dx, y0 + py + dy, colour)?;
                }
            }
            Ok(())
        })
    }
}

impl<DB: DrawingBackend> DrawingBackend for Scaled<DB> {
    type ErrorType = DB::ErrorType;

    /// The logical size: the inner backend's pixel size divided by the ratio, rounded, px.
    fn get_size(&self) -> (u32, u32) {
        let (w, h) = self.inner.get_size();
        (self.logical(w), self.logical(h))
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }

    /// One logical pixel: a filled rectangle of ratio × ratio physical pixels.
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let from = self.point(point);
        let to = self.point((point.0 + 1, point.1 + 1));
        self.inner.draw_rect(from, to, &color, true)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let (from, to) = (self.point(from), self.point(to));
        let style = self.style(style);
        self.inner.draw_line(from, to, &style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let (a, b) = (self.point(upper_left), self.point(bottom_right));
        let style = self.style(style);
        self.inner.draw_rect(a, b, &style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let path: Vec<BackendCoord> = path.into_iter().map(|p| self.point(p)).collect();
        let style = self.style(style);
        self.inner.draw_path(path, &style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let center = self.point(center);
        let radius = (f64::from(radius) * self.ratio).round() as u32;
        let style = self.style(style);
        self.inner.draw_circle(center, radius, &style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let vert: Vec<BackendCoord> = vert.into_iter().map(|p| self.point(p)).collect();
        let style = self.style(style);
        self.inner.fill_polygon(vert, &style)
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let pos = self.point(pos);
        let style = self.text(style);
        self.inner.draw_text(text, &style, pos)
    }

    /// The inner backend's measurement of the text in the scaled style, divided back to logical
    /// pixels (rounded).
    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let (w, h) = self.inner.estimate_text_size(text, &self.text(style))?;
        Ok((self.logical(w), self.logical(h)))
    }

    /// Blits the bitmap enlarged by the ratio (nearest neighbour, any bytes per pixel).
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (iw, ih): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let pixels = (iw as usize) * (ih as usize);
        if pixels == 0 {
            return Ok(());
        }
        let bpp = src.len() / pixels;
        let (ow, oh) = (
            self.length(iw as i32).max(0) as u32,
            self.length(ih as i32).max(0) as u32,
        );
        let mut out = Vec::with_capacity(ow as usize * oh as usize * bpp);
        for y in 0..oh {
            let sy = ((f64::from(y) / self.ratio) as u32).min(ih - 1);
            for x in 0..ow {
                let sx = ((f64::from(x) / self.ratio) as u32).min(iw - 1);
                let k = (sy as usize * iw as usize + sx as usize) * bpp;
                out.extend_from_slice(&src[k..k + bpp]);
            }
        }
        let pos = self.point(pos);
        self.inner.blit_bitmap(pos, (ow, oh), &out)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::chart::gearbox::{IdlerLevel, SpeedTotals};
    use crate::chart::testing::{elements, num, points};
    use crate::chart::{
        draw_convergence, draw_gearbox_totals, draw_time_response, ConvergenceData, GearboxTotals,
        ImpactMarker, TimeResponse,
    };
    use plotters::prelude::*;
    use plotters_svg::SVGBackend;

    /// Draws with `$draw(&area)` on a `$w` × `$h` SVG directly and through `Scaled` at `$r` on
    /// the physical size `$w·$r` × `$h·$r`; returns both documents and both results.
    macro_rules! direct_and_scaled {
        ($w:expr, $h:expr, $r:expr, $draw:expr) => {{
            let (w, h, r): (u32, u32, f64) = ($w, $h, $r);
            let mut direct = String::new();
            let a = {
                let root = SVGBackend::with_string(&mut direct, (w, h)).into_drawing_area();
                let out = $draw(&root).expect("draws directly");
                root.present().expect("present");
                out
            };
            let mut scaled = String::new();
            let b = {
                let physical = (
                    (f64::from(w) * r).round() as u32,
                    (f64::from(h) * r).round() as u32,
                );
                let backend = Scaled::new(SVGBackend::with_string(&mut scaled, physical), r);
                assert_eq!(backend.get_size(), (w, h), "logical size");
                let root = backend.into_drawing_area();
                let out = $draw(&root).expect("draws scaled");
                root.present().expect("present");
                out
            };
            (direct, scaled, a, b)
        }};
    }

    /// Two periods of an idler rattling between flanks y = sin and y + 0.3 mm, four impacts.
    fn response() -> TimeResponse {
        let j = 3e-4;
        let t: Vec<f64> = (0..=400).map(|k| 0.1 + f64::from(k) * 5e-5).collect();
        let y: Vec<f64> = t.iter().map(|t| 1e-4 * (100.0 * t).sin()).collect();
        let x: Vec<f64> = t
            .iter()
            .zip(&y)
            .map(|(t, y)| y + j * (0.5 + 0.5 * (300.0 * t).sin()))
            .collect();
        let impacts = [(40, 0), (120, 1), (250, 0), (330, 1)]
            .iter()
            .map(|&(k, flank)| ImpactMarker {
                t: t[k],
                x: x[k],
                flank,
            })
            .collect();
        TimeResponse {
            y_plus_backlash: y.iter().map(|v| v + j).collect(),
            t,
            x,
            y,
            impacts,
        }
    }

    fn totals() -> GearboxTotals {
        let names = ["1st", "2nd", "3rd"];
        GearboxTotals {
            speeds: (1..=3)
                .map(|e| SpeedTotals {
                    speed: e,
                    total_db: 70.0 + e as f64,
                    idlers: (1..=3)
                        .filter(|&i| i != e)
                        .map(|i| IdlerLevel {
                            stage: i,
                            name: names[i - 1].into(),
                            level_db: 64.0 + (i + e) as f64,
                        })
                        .collect(),
                    dominant_stage: if e == 3 { 2 } else { 3 },
                })
                .collect(),
            worst_speed: 3,
        }
    }

    fn convergence() -> ConvergenceData {
        serde_json::from_value(serde_json::json!({
            "initial_db": 80.0,
            "runs": [
                { "algorithm": "de", "history": { "points": [
                    { "evaluations": 4, "best_f": 79.0 }, { "evaluations": 12, "best_f": 77.5 } ] } },
                { "algorithm": "sbo", "history": { "points": [
                    { "evaluations": 6, "best_f": 78.0 }, { "evaluations": 12, "best_f": 76.9 } ] } }
            ]
        }))
        .expect("convergence data")
    }

    #[test]
    fn ratio_one_draws_byte_identical_svg() {
        let data = response();
        let (a, b, fa, fb) = direct_and_scaled!(700, 360, 1.0, |r| draw_time_response(r, &data));
        assert!(
            a.len() > 10_000 && a == b,
            "time response differs at ratio 1"
        );
        assert_eq!(fa, fb);
        let g = totals();
        let (a, b, ga, gb) = direct_and_scaled!(700, 360, 1.0, |r| draw_gearbox_totals(r, &g));
        assert!(
            a.contains("<rect") && a == b,
            "gearbox totals differ at ratio 1"
        );
        assert_eq!(ga, gb);
        let c = convergence();
        let (a, b, _, _) = direct_and_scaled!(700, 360, 1.0, |r| draw_convergence(r, &c));
        assert!(
            a.contains("<polyline") && a == b,
            "convergence differs at ratio 1"
        );
    }

    /// Within one logical pixel at ratio 2: text is measured at the doubled size, whose rounding
    /// may move a text-dependent layout step by one logical pixel.
    fn doubled(direct: f64, scaled: f64) -> bool {
        (scaled - 2.0 * direct).abs() <= 2.0
    }

    #[test]
    fn ratio_two_doubles_fonts_lines_marks_and_the_picture() {
        let data = response();
        let (w, h) = (640, 320);
        let (a, b, fa, fb) = direct_and_scaled!(w, h, 2.0, |r| draw_time_response(r, &data));
        let root = &elements(&b, "svg")[0];
        assert_eq!((num(root, "width"), num(root, "height")), (1280.0, 640.0));

        // Every text at twice the font size (exactly: plotters writes size / 1.24), at about
        // twice the position.
        let (ta, tb) = (elements(&a, "text"), elements(&b, "text"));
        assert!(ta.len() > 10 && ta.len() == tb.len());
        for (x, y) in ta.iter().zip(&tb) {
            assert_eq!(2.0 * num(x, "font-size"), num(y, "font-size"));
            assert!(doubled(num(x, "x"), num(y, "x")) && doubled(num(x, "y"), num(y, "y")));
        }
        // Every line and trace: twice the stroke width and twice the coordinates.
        let (pa, pb) = (elements(&a, "polyline"), elements(&b, "polyline"));
        assert!(pa.len() > 10 && pa.len() == pb.len());
        let mut vertices = 0;
        for (x, y) in pa.iter().zip(&pb) {
            assert_eq!(2.0 * num(x, "stroke-width"), num(y, "stroke-width"));
            let (p, q) = (points(x), points(y));
            assert_eq!(p.len(), q.len());
            for (p, q) in p.iter().zip(&q) {
                assert!(doubled(p.0, q.0) && doubled(p.1, q.1), "{p:?} → {q:?}");
            }
            vertices += p.len();
        }
        assert!(vertices > 3 * 400, "the traces are among the lines");
        // Impact circles: twice the radius.
        let (ca, cb) = (elements(&a, "circle"), elements(&b, "circle"));
        assert!(!ca.is_empty() && ca.len() == cb.len());
        for (x, y) in ca.iter().zip(&cb) {
            assert_eq!(2.0 * num(x, "r"), num(y, "r"));
            assert!(doubled(num(x, "cx"), num(y, "cx")) && doubled(num(x, "cy"), num(y, "cy")));
        }
        // The frames are in logical pixels: the same box as drawn directly, within a pixel.
        let (fa, fb) = (&fa[0], &fb[0]);
        for (p, q) in [
            (fa.left, fb.left),
            (fa.top, fb.top),
            (fa.width, fb.width),
            (fa.height, fb.height),
        ] {
            assert!((p - q).abs() <= 1.0, "{fa:?} vs {fb:?}");
        }
        assert_eq!((fa.x, fa.y), (fb.x, fb.y));
        assert!(fb.left + fb.width < f64::from(w) && fb.top + fb.height < f64::from(h));

        // Bar boxes of the gearbox chart are logical pixels too.
        let g = totals();
        let (_, _, ga, gb) = direct_and_scaled!(640, 320, 2.0, |r| draw_gearbox_totals(r, &g));
        assert_eq!(ga.bars.len(), gb.bars.len());
        for (p, q) in ga.bars.iter().zip(&gb.bars) {
            assert_eq!((p.speed, p.stage), (q.speed, q.stage));
            for (u, v) in [(p.x0, q.x0), (p.y0, q.y0), (p.x1, q.x1), (p.y1, q.y1)] {
                assert!((u - v).abs() <= 1, "{p:?} vs {q:?}");
            }
        }
    }

    /// Records what reaches it.
    #[derive(Default)]
    struct Recorder {
        calls: Vec<String>,
    }

    impl DrawingBackend for Recorder {
        type ErrorType = std::io::Error;
        fn get_size(&self) -> (u32, u32) {
            (301, 151)
        }
        fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<std::io::Error>> {
            Ok(())
        }
        fn present(&mut self) -> Result<(), DrawingErrorKind<std::io::Error>> {
            Ok(())
        }
        fn draw_pixel(
            &mut self,
            p: BackendCoord,
            _: BackendColor,
        ) -> Result<(), DrawingErrorKind<std::io::Error>> {
            self.calls.push(format!("pixel {p:?}"));
            Ok(())
        }
        fn draw_line<S: BackendStyle>(
            &mut self,
            a: BackendCoord,
            b: BackendCoord,
            s: &S,
        ) -> Result<(), DrawingErrorKind<std::io::Error>> {
            self.calls
                .push(format!("line {a:?} {b:?} w{}", s.stroke_width()));
            Ok(())
        }
        fn draw_rect<S: BackendStyle>(
            &mut self,
            a: BackendCoord,
            b: BackendCoord,
            s: &S,
            fill: bool,
        ) -> Result<(), DrawingErrorKind<std::io::Error>> {
            self.calls
                .push(format!("rect {a:?} {b:?} w{} {fill}", s.stroke_width()));
            Ok(())
        }
        fn draw_circle<S: BackendStyle>(
            &mut self,
            c: BackendCoord,
            r: u32,
            s: &S,
            fill: bool,
        ) -> Result<(), DrawingErrorKind<std::io::Error>> {
            self.calls
                .push(format!("circle {c:?} r{r} w{} {fill}", s.stroke_width()));
            Ok(())
        }
        fn draw_text<T: BackendTextStyle>(
            &mut self,
            text: &str,
            s: &T,
            p: BackendCoord,
        ) -> Result<(), DrawingErrorKind<std::io::Error>> {
            self.calls.push(format!("text {text} {p:?} {}", s.size()));
            Ok(())
        }
    }

    #[test]
    fn every_primitive_is_scaled_on_its_way_to_the_inner_backend() {
        let mut b = Scaled::new(Recorder::default(), 1.5);
        // 301 / 1.5 = 200.67 and 151 / 1.5 = 100.67 logical px.
        assert_eq!(b.get_size(), (201, 101));
        let red = BackendColor {
            alpha: 1.0,
            rgb: (255, 0, 0),
        };
        let thick = ShapeStyle {
            color: RED.to_rgba(),
            filled: false,
            stroke_width: 3,
        };
        b.draw_pixel((2, 4), red).unwrap();
        b.draw_line((10, 20), (30, -4), &thick).unwrap();
        b.draw_rect((2, 2), (4, 6), &red, true).unwrap();
        b.draw_circle((10, 10), 4, &thick, false).unwrap();
        let font = ("sans-serif", 13).into_font().color(&BLACK);
        b.draw_text("tick", &font, (100, 50)).unwrap();
        assert_eq!(
            b.inner().calls,
            [
                "rect (3, 6) (5, 8) w1 true", // one logical pixel: 1.5 × 1.5 px, rounded
                "line (15, 30) (45, -6) w5",  // 3 × 1.5 = 4.5 rounds to 5
                "rect (3, 3) (6, 9) w2 true", // stroke 1 × 1.5 rounds to 2
                "circle (15, 15) r6 w5 false",
                "text tick (150, 75) 19.5",
            ]
        );
        // Text is measured through the inner backend with the scaled style, whose box is the
        // original box times 1.5, and divided back: the logical size of the original text.
        let label = "a label of some length";
        let ((x0, y0), (x1, y1)) = font.layout_box(label).expect("layout");
        let (w, h) = ((x1 - x0) as u32, (y1 - y0) as u32);
        let to_physical_and_back = |v: u32| {
            let physical = (f64::from(v) * 1.5).round();
            (physical / 1.5).round() as u32
        };
        let measured = b.estimate_text_size(label, &font).unwrap();
        assert!(w > 50 && h > 5, "a measurable text");
        assert_eq!(measured, (to_physical_and_back(w), to_physical_and_back(h)));
        // What the inner backend saw was 1.5 times as large (its default measures the box).
        let inner = b.inner().estimate_text_size(label, &b.text(&font)).unwrap();
        assert!(
            (f64::from(inner.0) - 1.5 * f64::from(w)).abs() <= 2.0,
            "{inner:?}"
        );
    }
}
