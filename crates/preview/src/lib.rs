//! CPU preview renderer: toon shading, SSS tint, specular, inverted-hull outlines, inner lines, debug views.
