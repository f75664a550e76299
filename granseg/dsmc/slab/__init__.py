"""The slab wing: a gas between diffuse walls at different temperatures (or a periodic box
resolved in cells along z), optionally with gravity and spatial Enskog collisions, for the
thermal diffusion factor Lambda. Modules: sections (the scene's slab sections), spec
(operators), layout (slots), setup (constants, initial state), thermostat (local heating,
drift removal, repositioning), loop (the block loop), profiles (batch profiles and their
errors), slow_modes (the intruder mode time), analysis (SlabResult), enskog (spatial Enskog
collisions), profile_csv (files)."""
