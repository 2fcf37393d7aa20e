# The trade study's plots (docs/trade-study.md), drawn from the files scripts/trade/analyse.py
# writes: gnuplot -e "data='data/trade/plots'; images='docs/images'" scripts/trade/plots.gp
if (!exists("data")) data = 'data/trade/plots'
if (!exists("images")) images = 'docs/images'
set terminal pngcairo size 1400,900 font "DejaVu Sans,11" noenhanced
set grid lc rgb "#dddddd"
set key top left

# 1. The beach's wave height along the flume, each bake against linear shoaling and the
#    breaking criteria (Goda's breaker height, McCowan's 0.78 h).
set output images.'/trade-beach-profile.png'
set title 'Beach: wave height H(x) (max - min of the top surface over the recording) by resolution, with theory'
set xlabel 'x along the flume [m]'
set ylabel 'H [m]'
set xrange [0.4:3.1]
set yrange [0:0.22]
set y2label 'bed height [m] (right axis)'
set y2range [0:0.6]
set y2tics
set key top left
plot data.'/beach-theory.dat' using 1:5 axes x1y2 with filledcurves y1=0 lc rgb "#e8d8b0" title 'bed (right axis)', \
     data.'/beach-theory.dat' using 1:2 with lines lw 3 lc rgb "black" dt 2 title 'linear shoaling from the finest bake''s H0', \
     data.'/beach-theory.dat' using 1:3 with lines lw 2 lc rgb "#aa0000" dt 4 title 'Goda breaker height Hb(h)', \
     data.'/beach-theory.dat' using 1:4 with lines lw 2 lc rgb "#aa6600" dt 3 title 'McCowan 0.78 h', \
     data.'/beach-H-draft.dat' using 1:2 with lines lw 2 lc rgb "#88bbee" title 'draft (l0 0.04)', \
     data.'/beach-H-default.dat' using 1:2 with lines lw 2 lc rgb "#3377cc" title 'default (l0 0.02)', \
     data.'/beach-H-l00.014.dat' using 1:2 with lines lw 2 lc rgb "#115599" title 'l0 0.014', \
     data.'/beach-H-fine.dat' using 1:2 with lines lw 3 lc rgb "#002244" title 'fine (l0 0.01)', \
     data.'/beach-breaking.dat' using 2:3 with points pt 7 ps 2 lc rgb "#cc0000" title 'first overturn (mean x) and Hb'
unset y2label
unset y2tics
unset y2range
unset xrange
unset yrange

# 2. Convergence: cost and observables against the particle spacing, both scenes.
set output images.'/trade-convergence.png'
set multiplot layout 2,3 title 'Bake convergence: beach (solid) and wharf (dashed) against the particle spacing l0 (finest = reference)'
set logscale x
set xrange [0.047:0.0085]
set xtics (0.01, 0.014, 0.02, 0.04)
set xlabel 'l0 [m] (finer to the right)'
set key top left
set title 'bake wall time and peak memory'
set ylabel 'seconds'
set logscale y
plot data.'/beach-convergence.dat' using 1:2 with linespoints lw 2 pt 7 title 'beach bake s', \
     data.'/wharf-convergence.dat' using 1:2 with linespoints lw 2 pt 5 dt 2 title 'wharf bake s', \
     data.'/beach-convergence.dat' using 1:($12*10) with linespoints lw 1 pt 6 title 'beach peak MiB x 10', \
     data.'/wharf-convergence.dat' using 1:($12*10) with linespoints lw 1 pt 4 dt 2 title 'wharf peak MiB x 10'
unset logscale y
set title 'surface envelope error against the finest bake'
set ylabel 'mm'
plot data.'/beach-convergence.dat' using 1:4 with linespoints lw 2 pt 7 title 'beach RMS', \
     data.'/beach-convergence.dat' using 1:5 with linespoints lw 2 pt 6 title 'beach max', \
     data.'/wharf-convergence.dat' using 1:4 with linespoints lw 2 pt 5 dt 2 title 'wharf RMS', \
     data.'/wharf-convergence.dat' using 1:5 with linespoints lw 2 pt 4 dt 2 title 'wharf max'
set title 'wave height before breaking and run-up'
set ylabel 'mm'
plot data.'/beach-convergence.dat' using 1:6 with linespoints lw 2 pt 7 title 'beach Hb', \
     data.'/beach-convergence.dat' using 1:9 with linespoints lw 2 pt 6 title 'beach run-up (mean)', \
     data.'/wharf-convergence.dat' using 1:6 with linespoints lw 2 pt 5 dt 2 title 'wharf Hb', \
     data.'/wharf-convergence.dat' using 1:9 with linespoints lw 2 pt 4 dt 2 title 'wharf run-up at the wall'
set title 'breaking point (mean x of the first overturn)'
set ylabel 'x [m]'
plot data.'/beach-convergence.dat' using 1:7 with linespoints lw 2 pt 7 title 'beach', \
     data.'/wharf-convergence.dat' using 1:7 with linespoints lw 2 pt 5 dt 2 title 'wharf'
set title 'largest air pocket under a lip'
set ylabel 'mm'
plot data.'/beach-convergence.dat' using 1:8 with linespoints lw 2 pt 7 title 'beach', \
     data.'/wharf-convergence.dat' using 1:8 with linespoints lw 2 pt 5 dt 2 title 'wharf'
set title 'overturning frames, splash, seam'
set ylabel '% of recorded frames / candidates per frame / % of H'
plot data.'/beach-convergence.dat' using 1:10 with linespoints lw 2 pt 7 title 'beach overturning %', \
     data.'/beach-convergence.dat' using 1:11 with linespoints lw 2 pt 6 title 'beach splash per frame', \
     data.'/beach-convergence.dat' using 1:13 with linespoints lw 1 pt 8 title 'beach seam max % H', \
     data.'/wharf-convergence.dat' using 1:10 with linespoints lw 2 pt 5 dt 2 title 'wharf overturning %', \
     data.'/wharf-convergence.dat' using 1:11 with linespoints lw 2 pt 4 dt 2 title 'wharf splash per frame'
unset multiplot
unset logscale x
unset xrange
set xtics autofreq

# 3. The runtime: build time against surface error (p99, pixels at the study camera) per
#    knob, and the cost and frame rate against lines.
set output images.'/trade-runtime.png'
set multiplot layout 1,2 title 'Runtime on the default beach (256 lines unless stated; errors against full quality)'
set title 'CPU build time against surface error (p99, pixels)'
set xlabel 'p99 error [px]: 720 px, 50 deg, 1 m before line 0 (under 0.05 drawn at 0.05)'
set ylabel 'build ms per frame (one core)'
set logscale x
set xrange [0.05:30]
set key top right
plot data.'/knob-decimation.dat' using ($8 < 0.05 ? 0.05 : $8):2:1 with linespoints lw 2 pt 7 title 'decimation 0 .. 10 mm', \
     '' using ($8 < 0.05 ? 0.05 : $8):2:(sprintf('%g mm', $1)) with labels offset 1.5,0.6 notitle, \
     data.'/knob-thinning.dat' using ($8 < 0.05 ? 0.05 : $8):2 with linespoints lw 2 pt 5 title 'thinning from 4 / 2 / 1 m', \
     data.'/knob-stride.dat' using ($8 < 0.05 ? 0.05 : $8):2 with linespoints lw 2 pt 9 title 'every 2nd .. 16th line (128 .. 16 lines)', \
     data.'/knob-smoothing.dat' using ($8 < 0.05 ? 0.05 : $8):2 with linespoints lw 2 pt 11 title 'smoothing passes 0 / 2 / 3', \
     data.'/knob-spray.dat' using ($8 < 0.05 ? 0.05 : $8):2 with points pt 13 ps 1.5 title 'spray cap 1024 .. 0 (no surface error)'
unset logscale x
unset xrange
set logscale x 2
set title 'cost against lines (full quality); fps at the study''s load (table)'
set xlabel 'lines'
set ylabel 'build ms (one core)'
set y2label 'llvmpipe fps at 1280x720'
set y2tics
set ytics nomirror
set key top left
plot data.'/knob-lines.dat' using 1:2 with linespoints lw 2 pt 7 title 'CPU build ms (lod_error)', \
     data.'/fps-lines.dat' using 1:2 axes x1y2 with linespoints lw 2 pt 5 title 'fps, full quality (right)', \
     data.'/fps-lines.dat' using 1:3 axes x1y2 with linespoints lw 2 pt 4 dt 2 title 'fps, default LOD (right)'
unset multiplot
