"""What the player sees. The only package that imports OpenGL.

It draws the plain frame description that states hand it (`game.frame.Frame`); it never reaches
into physics or rules. `null.NullRenderer` stands in for it under SDL's dummy driver.

May import: OpenGL, pygame (window, fonts, images), numpy, game.frame. Two exceptions:
`samples` (development frames for the tests and the render benchmark) reads a real
`game.physics.MatchWorld` when there is one, and `skinned_model.model_of_mesh` (the tool side
of a character's glTF body) builds a `game.content.models.Model`. Modules: `gl` (GLRenderer,
which composes `passes`: stadium, bodies, cloth, screen, preview, each owning its GL objects),
`stadium` / `meshes` / `bodies` / `skinning` / `skinned_model` (geometry as numpy, no GL),
`camera` (the projection maths tests share), `glsl` (the GLSL sources), `programs` (compiling
and linking them), `gpu` (buffers, textures, counted draws), `text` and `ui` (cached font
textures, HUD, menus), `window` (the context, F11, resizing, pixels, PNGs).
"""
