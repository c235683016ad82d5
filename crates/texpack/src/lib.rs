//! Channel packing, unpacking and checking of ilm and other channel-packed textures by declared schema.
