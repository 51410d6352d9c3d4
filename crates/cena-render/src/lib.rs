//! The GPU side of cena. It draws a scene model into any texture view, so a
//! window and an offscreen test share one render path.
