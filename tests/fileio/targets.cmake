# Targets that are not plain new files: devices and FIFOs of the test's own (never the system's
# /dev), symlinks planted at the temporary names the programs used to write through, hard links,
# symlinks and a file of another user.

# A character device (null, c 1 3) as the trace: written through, still a device afterwards.
fileio_test(trace_to_a_device
  STEP1 "${F}|device|null|1|3"
  STEP2 "${R}|-o|a.png|--trace|null"
  STEP3 "${F}|kind|null|char"
  STEP4 "${C}|size|a.png|128|96")
# A full device (c 1 7): exit 1 naming it, and it stays a device.
fileio_test(words_to_a_full_device
  STEP1 "${F}|device|full|1|7"
  STEP2 "${G}|asm|${_scripts}/boxes.gws|-o|full" EXIT2 1 STDERR2 "gmr27: cannot write 'full': No space left on device"
  STEP3 "${F}|kind|full|char"
  STEP4 "${R}|-o|a.png|--trace|full" EXIT4 1 STDERR4 "cannot write 'full': No space left on device"
  ABSENT4 "${_work}/words_to_a_full_device/a.png")
# FIFOs as the trace and as the image: the bytes that come out are the trace and the picture.
fileio_test(trace_and_image_to_fifos
  STEP1 "${F}|fifo|t.fifo|t.gmr|${R}|-o|a.png|--trace|t.fifo"
  STEP2 "${F}|kind|t.fifo|fifo"
  STEP3 "${G}|replay|t.gmr|-o|b.png"
  STEP4 "${C}|same|a.png|b.png"
  STEP5 "${F}|fifo|p.png|copy.png|${R}|-o|p.png"
  STEP6 "${C}|same|a.png|copy.png")

# Symlinks planted at the names the old writers used, pointing at a file that must survive:
# gmr27 asm's "out.bin.partial" and imageio's ".pic.tmp<PID>.png" (fileio_check plant puts the
# program's own process id in). The names fileio may use are planted in the unit tests
# (OutputFileTest.PlantedSymlinksAtEveryTemporaryNameAreNeverFollowed).
fileio_test(planted_symlinks
  STEP1 "${E}|-E|copy|${_scene}|victim.txt"
  STEP2 "${E}|-E|create_symlink|victim.txt|out.bin.partial"
  STEP3 "${G}|asm|${_scripts}/boxes.gws|-o|out.bin"
  STEP4 "${E}|-E|compare_files|victim.txt|${_scene}"
  STEP5 "${F}|plant|.pic.tmp{pid}.png|victim.txt|${R}|-o|pic.png"
  STEP6 "${E}|-E|compare_files|victim.txt|${_scene}")

# Hard links and symlinks keep naming the new content: surfsup format and tempus render.
fileio_test(hard_links_kept
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${E}|-E|create_hardlink|u.surf|v.surf"
  STEP3 "${S}|format|u.surf" STDOUT3 "u.surf: reformatted"
  STEP4 "${E}|-E|compare_files|v.surf|${_surf}/formatted.surf"
  STEP5 "${F}|links|u.surf|2")
fileio_test(hard_linked_image
  STEP1 "${R}|-o|outlined.png|--outlines"
  STEP2 "${R}|-o|b.png"
  STEP3 "${E}|-E|create_hardlink|b.png|c.png"
  STEP4 "${R}|-o|b.png|--outlines"
  STEP5 "${F}|links|b.png|2"
  STEP6 "${C}|same|outlined.png|c.png")
fileio_test(symlink_kept
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${E}|-E|create_symlink|u.surf|link.surf"
  STEP3 "${S}|format|link.surf" STDOUT3 "link.surf: reformatted"
  STEP4 "${F}|kind|link.surf|symlink"
  STEP5 "${E}|-E|compare_files|u.surf|${_surf}/formatted.surf")

# A file of another user (given to nobody, as root) is refused: exit 1, left as it was, still
# theirs. Before, surfsup format replaced it with a file of root's.
fileio_test(file_of_another_user
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${F}|give-away|u.surf"
  STEP3 "${S}|format|u.surf" EXIT3 1 STDERR3 "u.surf: error: cannot write 'u.surf': the file belongs to another user \\(uid 65534"
  STEP4 "${F}|owner|u.surf|65534"
  STEP5 "${E}|-E|compare_files|u.surf|${_surf}/unformatted.surf"
  STEP6 "${R}|-o|a.png|--trace|u.surf" EXIT6 1 STDERR6 "tempus: error: cannot write 'u.surf': the file belongs"
  ABSENT6 "${_work}/file_of_another_user/a.png")
fileio_test(image_of_another_user
  STEP1 "${R}|-o|a.png"
  STEP2 "${F}|give-away|a.png"
  STEP3 "${R}|-o|a.png|--outlines" EXIT3 1 STDERR3 "cannot write 'a.png': the file belongs to another user"
  STEP4 "${F}|owner|a.png|65534")
