# The sound feature (vol/audio): tones, where they are heard, the OpenAL Soft loopback mix, WAV files,
# and `volumetrics pick --sound` run as a child process.
vol_add_test(vol_audio_tests SOURCES audio/audio_test.cpp audio/pick_sound_test.cpp LIBS vol_audio vol_glyphs)
add_dependencies(vol_audio_tests volumetrics)
