# Renders one frame of a granlab run (the F.xmf beside granlab run --out F.h5) with pvbatch:
# the bonds coloured by their normal strain, the particles as disks of their radius.
#   xvfb-run -a pvbatch scripts/render_frame.py F.xmf OUT.png [TIME_INDEX (default: the last)]
# Rendering needs a display: xvfb-run (Debian's xvfb) gives pvbatch one.
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             Render, SaveScreenshot, Show, XDMFReader)

# ParaView 5.11's XDMF 3 reader joins a bare file name to its data files without a separator
# ("F.xmfF.frames.h5"): an absolute path avoids it in every reader.
xmf, png = os.path.abspath(sys.argv[1]), sys.argv[2]
# ParaView's XDMF 2 reader gives each frame's grids as named blocks (particles, bonds, breaks).
reader = XDMFReader(FileNames=[xmf])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
t = times[int(sys.argv[3])] if len(sys.argv) > 3 else times[-1]

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1600, 1000]
view.ViewTime = t
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# One representation of the three grids: the particles' vertices (no strain: drawn in the
# NaN colour, light grey) as spheres, the bonds' lines coloured by their strain.
rep = Show(reader, view)
rep.SetRepresentationType("Surface")
rep.PointSize = 7.0
rep.RenderPointsAsSpheres = 1
rep.LineWidth = 3.0
ColorBy(rep, ("CELLS", "strain"))
lut = GetColorTransferFunction("strain")
lut.ApplyPreset("Cool to Warm", True)
rep.RescaleTransferFunctionToDataRange(True, False)
lut.NanColor = [0.75, 0.75, 0.75]
bar = GetScalarBar(lut, view)
bar.Title = "bond strain u_n / d0"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
rep.SetScalarBarVisibility(view, True)

view.ResetCamera()
Render(view)
SaveScreenshot(png, view, ImageResolution=[1600, 1000])
print("wrote %s (time %g s of %d frames)" % (png, t, len(times)), flush=True)
# pvbatch 5.11 aborts while tearing down its X window after the picture is saved: leave first.
os._exit(0)
