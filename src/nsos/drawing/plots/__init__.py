"""The plot functions of the figure registry (``nsos.drawing.figures``): ``plot(data, spec)`` draws a
figure from its tables ``data = {"table": DataFrame, "fit": DataFrame}`` and the config keys
``spec`` its entry declares, and returns the matplotlib figure (``nsos.pipeline.render`` saves it)."""
