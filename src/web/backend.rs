//! One drawing backend for the page's canvases and its SVG exports.
//!
//! Every chart of the page is drawn twice: on a canvas and, for the
//! export buttons, as SVG text. Drawing code generic over the backend
//! would be compiled once per backend; [`PageBackend`] dispatches to
//! either at run time, so the module holds one copy of every chart, at
//! the cost of a branch per drawing call (tens to a few thousand calls a
//! frame). Its canvas also paints a slip map's elements as one image
//! ([`CellRaster`]).

use crate::plot::slipmap::CellRaster;
use plotters::prelude::SVGBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{Clamped, JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};

/// A canvas of the page or an SVG text being written.
pub enum PageBackend<'a> {
    /// A canvas element, drawn through plotters and, for images, through
    /// its 2d context.
    Canvas(CanvasBackend, CanvasRenderingContext2d),
    /// SVG text written into a string.
    Svg(SVGBackend<'a>),
}

/// A drawing error of either backend, as its message.
#[derive(Debug)]
pub struct BackendError(String);

impl std::fmt::Display for BackendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BackendError {}

impl<'a> PageBackend<'a> {
    /// The backend of a canvas element, or None without a 2d context.
    pub fn canvas(canvas: HtmlCanvasElement) -> Option<Self> {
        let context = canvas
            .get_context("2d")
            .ok()??
            .dyn_into::<CanvasRenderingContext2d>()
            .ok()?;
        Some(PageBackend::Canvas(
            CanvasBackend::with_canvas_object(canvas)?,
            context,
        ))
    }
}

fn js_failure(e: JsValue) -> DrawingErrorKind<BackendError> {
    DrawingErrorKind::DrawingError(BackendError(
        e.as_string()
            .unwrap_or_else(|| "canvas: image failed".into()),
    ))
}

thread_local! {
    /// The scratch canvas of the last image and its 2d context, kept
    /// between paints: making a canvas and its context costs more than
    /// the image itself.
    static SCRATCH: std::cell::RefCell<Option<(HtmlCanvasElement, CanvasRenderingContext2d)>> =
        const { std::cell::RefCell::new(None) };
}

/// The scratch canvas, `size` pixels large (a canvas of another size is
/// resized, which clears it; `putImageData` then writes every pixel).
fn scratch_canvas(
    size: (u32, u32),
) -> Result<Option<(HtmlCanvasElement, CanvasRenderingContext2d)>, DrawingErrorKind<BackendError>> {
    let kept = SCRATCH.with(|s| s.borrow().clone());
    let (canvas, context) = match kept {
        Some(pair) => pair,
        None => {
            let Some(document) = web_sys::window().and_then(|w| w.document()) else {
                return Ok(None);
            };
            let canvas: HtmlCanvasElement = document
                .create_element("canvas")
                .map_err(js_failure)?
                .dyn_into()
                .map_err(|_| js_failure(JsValue::from_str("canvas: no scratch canvas")))?;
            let Some(context) = canvas
                .get_context("2d")
                .map_err(js_failure)?
                .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
            else {
                return Ok(None);
            };
            SCRATCH.with(|s| *s.borrow_mut() = Some((canvas.clone(), context.clone())));
            (canvas, context)
        }
    };
    if canvas.width() != size.0 {
        canvas.set_width(size.0);
    }
    if canvas.height() != size.1 {
        canvas.set_height(size.1);
    }
    Ok(Some((canvas, context)))
}

/// On a canvas an opaque image is put in place; one with transparent
/// pixels goes through a scratch canvas and `drawImage`, so that they
/// leave what is under them (a bare `putImageData` would overwrite them).
impl CellRaster for PageBackend<'_> {
    fn paint_rgba(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        rgba: &[u8],
    ) -> Result<bool, DrawingErrorKind<BackendError>> {
        let PageBackend::Canvas(_, context) = self else {
            return Ok(false);
        };
        let image = ImageData::new_with_u8_clamped_array_and_sh(Clamped(rgba), size.0, size.1)
            .map_err(js_failure)?;
        if rgba.chunks_exact(4).all(|p| p[3] == 255) {
            context
                .put_image_data(&image, f64::from(pos.0), f64::from(pos.1))
                .map_err(js_failure)?;
            return Ok(true);
        }
        let Some((scratch, scratch_context)) = scratch_canvas(size)? else {
            return Ok(false);
        };
        scratch_context
            .put_image_data(&image, 0.0, 0.0)
            .map_err(js_failure)?;
        context
            .draw_image_with_html_canvas_element(&scratch, f64::from(pos.0), f64::from(pos.1))
            .map_err(js_failure)?;
        Ok(true)
    }
}

fn cast<E: std::error::Error + Send + Sync>(
    e: DrawingErrorKind<E>,
) -> DrawingErrorKind<BackendError> {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(BackendError(e.to_string()))
        }
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// Calls the same method on whichever backend `self` holds.
macro_rules! either {
    ($self:expr, $b:ident => $call:expr) => {
        match $self {
            PageBackend::Canvas($b, _) => $call.map_err(cast),
            PageBackend::Svg($b) => $call.map_err(cast),
        }
    };
}

impl DrawingBackend for PageBackend<'_> {
    type ErrorType = BackendError;

    fn get_size(&self) -> (u32, u32) {
        match self {
            PageBackend::Canvas(b, _) => b.get_size(),
            PageBackend::Svg(b) => b.get_size(),
        }
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.ensure_prepared())
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.present())
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.draw_pixel(point, color))
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.draw_line(from, to, style))
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.draw_rect(upper_left, bottom_right, style, fill))
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        // Collected once so that the two arms share one iterator type.
        let path: Vec<BackendCoord> = path.into_iter().collect();
        either!(self, b => b.draw_path(path.iter().copied(), style))
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.draw_circle(center, radius, style, fill))
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        let vert: Vec<BackendCoord> = vert.into_iter().collect();
        either!(self, b => b.fill_polygon(vert.iter().copied(), style))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.draw_text(text, style, pos))
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<BackendError>> {
        either!(self, b => b.estimate_text_size(text, style))
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<BackendError>> {
        either!(self, b => b.blit_bitmap(pos, size, src))
    }
}
