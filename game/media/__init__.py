"""Video for the game: PyAV decoding into RGB frames on a thread, timed playback, clip export.

Owns: `VideoPlayer` (an intro played once before a match, or looped in the character-select
panel; a title card stands in for any video that cannot be played), `title_card`,
`ClipWriter` / `export_clip` (H.264 MP4 export, written under a temporary name and renamed when
complete), `replay_export` (a saved replay re-simulated and drawn by a renderer handed in; also
`python main.py --replay FILE --export CLIP`) and `background_export` (F9 in the replay screen:
a child process makes the clip while the game goes on).

May import: av, numpy, the standard library, and game.frame (plain data: `VideoView`);
replay_export also builds frames with game.replay / game.match / game.states.scene, and
background_export asks game.settings for the player's data folder (beside saved replays), and
export takes the partial clips' names and their sweep from game.settings (one place for every
temporary file the game leaves to clean). No OpenGL
here: pictures leave this package as numpy arrays, `game.render.video_texture` uploads them, and
only replay_export's command-line entry opens the GL renderer (lazily, after choosing the route).
"""

from game.media.export import ClipWriter, ProgressBar, export_clip
from game.media.player import VideoInfo, VideoPlayer, VideoProblem, open_video
from game.media.titlecard import title_card

__all__ = ["ClipWriter", "ProgressBar", "VideoInfo", "VideoPlayer", "VideoProblem", "export_clip",
           "open_video", "title_card"]
