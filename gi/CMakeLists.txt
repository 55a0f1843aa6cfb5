# gi/: the host side of the GI kernel (buffers, dispatch, bounce iteration). Empty until the
# hemisphere rasterizer lands (issue 5); the directory exists so the layout is fixed from day one.
