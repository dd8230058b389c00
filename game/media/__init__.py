"""Video for the game: PyAV decoding into RGB frames on a thread, timed playback, clip export.

Owns: `VideoPlayer` (an intro played once before a match, or looped in the character-select
panel; a title card stands in for any video that cannot be played), `title_card`, and
`ClipWriter` (H.264 MP4 export, written under a temporary name and renamed when complete).

May import: av, numpy, the standard library, and game.frame (plain data: `VideoView`). No
OpenGL and no pygame here: pictures leave this package as numpy arrays, and
`game.render.video_texture` uploads them to the GPU.
"""

from game.media.export import ClipWriter, ProgressBar, export_clip
from game.media.player import VideoInfo, VideoPlayer, VideoProblem, open_video
from game.media.titlecard import title_card

__all__ = ["ClipWriter", "ProgressBar", "VideoInfo", "VideoPlayer", "VideoProblem", "export_clip",
           "open_video", "title_card"]
