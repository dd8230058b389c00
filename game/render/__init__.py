"""What the player sees. The only package that imports OpenGL.

It draws the plain frame description that states hand it (`game.frame.Frame`); it never reaches
into physics or rules. `null.NullRenderer` stands in for it under SDL's dummy driver.
"""
