"""Video for the game: PyAV decoding into RGB frames on a thread, timed playback, clip export.

Owns: `VideoPlayer` (an intro played once before a match, or looped in the character-select
panel; a title card stands in for any video that cannot be played), `title_card`,
`ClipWriter` / `export_clip` (H.264 MP4 export, written under a temporary name and renamed when
complete) and `background_export` (F9 in the replay screen: a child process, `python -m
game.replay_export`, makes the clip while the game goes on).

May import: av, numpy, the standard library, game.frame (plain data: `VideoView`), game.replay
(the file a background export hands its child) and game.settings (the player's data folder, the
partial clips' names and their sweep: one place for every temporary file the game leaves to
clean). No OpenGL, no game.render, no game.states or game.match: pictures leave this package as
numpy arrays and `game.render.video_texture` uploads them; building a replay's frames and
drawing them is `game.replay_export`'s (tests/test_layering.py checks all of this).
"""

from game.media.export import ClipWriter, ProgressBar, export_clip
from game.media.player import VideoInfo, VideoPlayer, VideoProblem, open_video
from game.media.titlecard import title_card

__all__ = ["ClipWriter", "ProgressBar", "VideoInfo", "VideoPlayer", "VideoProblem", "export_clip",
           "open_video", "title_card"]
