# Write failures: a file-size limit (bash's "trap '' XFSZ; ulimit -f N") and, where the test can
# mount one, a tiny full tmpfs. Each output that cannot be written whole is exit 1 naming it, and
# no output of the run is left: with several outputs, the last one failing takes the others with
# it, and the files that were there before stay. fig00's picture is 4,107 bytes as PNG, its GIF
# 63,001, its records 90,449, its trace 77,695; its frames grow from 317 to 4,107 bytes.

fileio_test(limit_png
  STEP1 "${F}|fsize|2048|${R}|-o|a.png" EXIT1 1 STDERR1 "tempus: error: cannot write 'a.png': File too large"
  ABSENT1 "${_work}/limit_png/a.png")
fileio_test(limit_last_of_several
  STEP1 "${F}|fsize|10000|${R}|-o|a.png|--gif|a.gif" EXIT1 1 STDERR1 "cannot write 'a.gif': File too large"
  ABSENT1 "${_work}/limit_last_of_several/a.png"
  STEP2 "${F}|fsize|10000|${R}|-o|a.png|--records|r.exr" EXIT2 1 STDERR2 "cannot write 'r.exr': File too large"
  ABSENT2 "${_work}/limit_last_of_several/a.png"
  STEP3 "${F}|fsize|10000|${R}|-o|a.png|--trace|t.gmr" EXIT3 1 STDERR3 "cannot write 't.gmr': File too large"
  ABSENT3 "${_work}/limit_last_of_several/t.gmr"
  STEP4 "${F}|kind|a.png|absent")
# A run that fails leaves the files of an earlier run as they were.
fileio_test(limit_keeps_previous_outputs
  STEP1 "${R}|-o|a.png|--records|r.exr"
  STEP2 "${E}|-E|copy|a.png|keep.png"
  STEP3 "${F}|fsize|10000|${R}|-o|a.png|--outlines|--records|r.exr" EXIT3 1 STDERR3 "cannot write 'r.exr'"
  STEP4 "${C}|same|a.png|keep.png"
  STEP5 "${F}|leftovers|.")
# --frames: each frame is its own file, written as its box arrives; the first that does not fit
# stops them, the run fails, and it says which frames it keeps (whole files, each decodable).
fileio_test(limit_frames
  STEP1 "${F}|fsize|1000|${R}|-o|a.png|--frames|f" EXIT1 1
  STDERR1 "cannot write 'f/frame-0004.png': File too large.*note: the 4 frames written before the failure are kept in 'f'"
  ABSENT1 "${_work}/limit_frames/f/frame-0004.png"
  STEP2 "${C}|size|f/frame-0003.png|128|96"
  STEP3 "${F}|kind|f/frames.txt|absent"
  STEP4 "${F}|kind|a.png|absent"
  STEP5 "${F}|leftovers|f")
# A frame larger than the device streams to its file; the limit stops it there too.
fileio_test(limit_streamed
  STEP1 "${F}|fsize|4096|${T}|render|${PROJECT_SOURCE_DIR}/tests/scale/scene.surf|--quiet|-o|big.png" EXIT1 1
  STDERR1 "cannot write 'big.png': File too large" ABSENT1 "${_work}/limit_streamed/big.png")
fileio_test(limit_gmr27
  STEP1 "${F}|fsize|512|${G}|run|${_scripts}/picture.gws|-o|p.png" EXIT1 1 STDERR1 "gmr27: cannot write 'p.png': File too large"
  ABSENT1 "${_work}/limit_gmr27/p.png"
  STEP2 "${G}|asm|${_scripts}/boxes.gws|--trace|--size|128x64|-o|b.gmr"
  STEP3 "${F}|fsize|128|${G}|replay|b.gmr|-o|b.png" EXIT3 1 STDERR3 "cannot write 'b.png': File too large"
  ABSENT3 "${_work}/limit_gmr27/b.png"
  STEP4 "${F}|fsize|32|${G}|asm|${_scripts}/picture.gws|-o|w.words" EXIT4 1 STDERR4 "cannot write 'w.words': File too large"
  ABSENT4 "${_work}/limit_gmr27/w.words")
# perfplot's chart (4,024 bytes) and its trace (2,345): the trace fits, the chart does not, and
# neither is left.
fileio_test(limit_perfplot
  STEP1 "${F}|fsize|3000|$<TARGET_FILE:perfplot>|${PROJECT_SOURCE_DIR}/tests/perfplot/data/scaling.json|--series|one=^pointSources/[0-9]+/1/|-o|c.png|--trace|c.gmr"
  EXIT1 1 STDERR1 "perfplot: error: cannot write 'c.png': File too large"
  ABSENT1 "${_work}/limit_perfplot/c.png"
  STEP2 "${F}|kind|c.gmr|absent")

# A full file system: a 64 KiB tmpfs filled to the brim (fileio_check tmpfs, which lists what is
# left in it). Before, gmr27 asm left a 0-byte file there and exited 0.
fileio_test(full_disk
  STEP1 "${F}|tmpfs|65536|0|${G}|asm|${_scripts}/picture.gws|-o|tmpfs/w.words" STDOUT1 "^exit 1\n$"
  STDERR1 "gmr27: cannot write 'tmpfs/w.words': No space left on device"
  STEP2 "${F}|tmpfs|65536|0|${R}|-o|tmpfs/a.png|--trace|tmpfs/t.gmr" STDOUT2 "^exit 1\n$"
  STDERR2 "cannot write 'tmpfs/(a.png|t.gmr)': No space left on device")
# Frames on a disk that fills up: the frames that fitted are kept, whole.
fileio_test(full_disk_frames
  STEP1 "${F}|tmpfs|65536|8192|${R}|-o|a.png|--frames|tmpfs/f" STDOUT1 "^exit 1\nf -\n$"
  STDERR1 "No space left on device.*note: the [1-9][0-9]* frames? written before the failure (is|are) kept in 'tmpfs/f'"
  STEP2 "${C}|size|tmpfs-after/f/frame-0000.png|128|96"
  STEP3 "${F}|leftovers|tmpfs-after/f"
  STEP4 "${F}|kind|a.png|absent")

# Standard output: a listing to a full device of the test's own (c 1 7) is exit 1, said.
fileio_test(stdout_full
  STEP1 "${F}|device|full|1|7"
  STEP2 "${G}|asm|${_scripts}/boxes.gws|-o|w.words"
  STEP3 "${F}|stdout|full|${G}|disasm|w.words" EXIT3 1 STDERR3 "^gmr27: cannot write standard output: No space left on device\n$"
  STEP4 "${F}|stdout|full|${T}|points|${_scene}" EXIT4 1 STDERR4 "tempus: error: cannot write standard output: No space left on device"
  STEP5 "${F}|stdout|full|${S}|check|${_surf}/formatted.surf" EXIT5 1 STDERR5 "surfsup: error: cannot write standard output"
  STEP6 "${F}|stdout|full|${G}|asm|${_scripts}/boxes.gws" EXIT6 1 STDERR6 "gmr27: cannot write standard output")
