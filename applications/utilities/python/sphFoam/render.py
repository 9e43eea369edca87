"""ParaView pictures for the pvbatch scripts sphRenderSequence and
sphVofRender: view, label, time series, colouring, particles, PNG."""
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate,
                             GetColorTransferFunction, OpenDataFile, Render,
                             SaveScreenshot, Show, Text)


def view(size, axes=False):
    """A render view of size [width, height]: white, parallel projection"""
    v = GetActiveViewOrCreate("RenderView")
    v.ViewSize = size
    v.Background = [1, 1, 1]
    try:
        # ParaView >= 5.10 paints the palette's background unless told not to
        v.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    v.OrientationAxesVisibility = int(axes)
    v.CameraParallelProjection = 1
    return v


def label(view, fontSize):
    """A black text in the upper left corner: each picture sets its .Text"""
    text = Text(Text="")
    d = Show(text, view)
    d.FontSize = fontSize
    d.Color = [0, 0, 0]
    d.WindowLocation = "Upper Left Corner"
    return text


def series(path):
    """The reader of a time series (.pvd, foamToVTK's .vtm.series) and its
    times; (None, []) when there is no such file"""
    if not os.path.isfile(path):
        return None, []
    reader = OpenDataFile(path)
    reader.UpdatePipelineInformation()
    return reader, list(reader.TimestepValues)


def nearest(times, t):
    """The one of times nearest to t (None if there are none)"""
    return min(times, key=lambda s: abs(s - t)) if times else None


def spread(times, n):
    """n of the times, the first, the last and evenly spread between"""
    return [times[int(round(k*(len(times) - 1)/(n - 1.0)))] for k in range(n)]


def colour(disp, view, array, colours, bar=False):
    """Colour a display by a point array over [0, 1]: colours is a preset's
    name or RGBPoints; returns the lookup table (to rescale it)"""
    ColorBy(disp, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    if isinstance(colours, str):
        lut.ApplyPreset(colours, True)
    else:
        lut.RGBPoints = colours
    lut.RescaleTransferFunction(0.0, 1.0)
    disp.SetScalarBarVisibility(view, bar)
    return lut


def particles(source, view, size, colours):
    """A cloud's points as spheres of size pixels, coloured by dropId"""
    d = Show(source, view)
    d.SetRepresentationType("Points")
    d.PointSize = size
    d.RenderPointsAsSpheres = 1
    colour(d, view, "dropId", colours)
    return d


def save(view, path):
    """Render the view and write it to path, a PNG of the view's size"""
    Render(view)
    SaveScreenshot(path, view, ImageResolution=list(view.ViewSize))
