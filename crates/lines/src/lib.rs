//! Motomura line textures, the UV strips that carry them, and UV-layout checks.
