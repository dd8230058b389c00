"""The GL renderer's passes, split by job; each owns its GL objects and frees them in
`release()`, and game.render.gl.GLRenderer composes them.

- `stadium`: crowd, static stadium, sky, lamp glows, and the still camera's picture of them;
- `bodies`: shadows, traced capsules (poles, parts without a mesh), skinned bodies, the ball;
- `cloth`: flags and the net, a buffer per cloth updated in place, and the flags' poles;
- `screen`: the 2D layers (effects, HUD, menus, select, video, overlay, F3);
- `preview`: a keeper drawn to scale in a box of the select screen (through `bodies`);
- `shared`: programs with their uniforms, loaded textures, key lights, the frame's start state.
"""
