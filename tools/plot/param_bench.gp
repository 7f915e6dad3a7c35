# Plots of `semiwave bench-param`'s CSV (the seed paper's Figure 2 and a distortion companion).
# Usage: gnuplot -e "csv='DIR/param_bench.csv'; outdir='DIR'" tools/plot/param_bench.gp
# Columns: 1 patch, 2 patch_vertices, 3 method, 4 solver, 5 preconditioner, 6 iterations,
# 7 seconds (thread CPU), 8 seconds_min, 9 solve_seconds, 10 wall_seconds, 11 residual, 12 flipped,
# 13 stretch_l2, 14 angle_distortion_mean, 15 error. Rows are grouped by case, so lines connect.
set datafile separator ","
set key top left box opaque
set grid
set logscale xy
set xlabel "patch vertices"
set format y "%g"
set xrange [50:40000]

# Rows of one case; failed rows (seconds 0, error set) are skipped.
pick(m, s, p, col) = (strcol(3) eq m && strcol(4) eq s && strcol(5) eq p && column(7) > 0) ? column(col) : 1/0

set terminal svg size 900,600 dynamic font "sans,13"
set output outdir."/param_time.svg"
set title "Parameterization time against patch size (median of repetitions; geodesic discs)"
set ylabel "CPU seconds (weights + assembly + solve)"
plot csv using 2:(pick("shape-preserving","bicgstab","ilut",7)) with linespoints lw 2 pt 7 title "shape-preserving + Bi-CGSTAB (ILUT)", \
     csv using 2:(pick("harmonic","cg","ic",7)) with linespoints lw 2 pt 5 title "harmonic + CG (IC)", \
     csv using 2:(pick("shape-preserving","direct","lu",7)) with linespoints lw 2 pt 9 dt 2 title "shape-preserving + SparseLU", \
     csv using 2:(pick("harmonic","direct","ldlt",7)) with linespoints lw 2 pt 11 dt 2 title "harmonic + SimplicialLDLT", \
     csv using 2:(pick("shape-preserving","bicgstab","jacobi",7)) with linespoints lw 1 pt 6 dt 3 title "shape-preserving + Bi-CGSTAB (Jacobi)", \
     csv using 2:(pick("harmonic","cg","jacobi",7)) with linespoints lw 1 pt 4 dt 3 title "harmonic + CG (Jacobi)", \
     csv using 2:(pick("harmonic","bicgstab","ilut",7)) with linespoints lw 1 pt 3 dt 4 title "harmonic + Bi-CGSTAB (ILUT)"

set output outdir."/param_distortion.svg"
set title "Local shape: mean angle distortion"
set ylabel "mean |angle 3D - angle 2D| (radians)"
unset logscale y
plot csv using 2:(pick("shape-preserving","direct","lu",14)) with linespoints lw 2 pt 7 title "shape-preserving", \
     csv using 2:(pick("harmonic","direct","ldlt",14)) with linespoints lw 2 pt 5 title "harmonic", \
     csv using 2:(pick("mean-value","bicgstab","ilut",14)) with linespoints lw 1 pt 9 title "mean-value", \
     csv using 2:(pick("uniform","cg","jacobi",14)) with linespoints lw 1 pt 11 title "uniform (Tutte)"

set output outdir."/param_stretch.svg"
set title "L2 stretch (Sander et al. 2001; 1 = isometry up to scale)"
set ylabel "L2 stretch"
plot csv using 2:(pick("shape-preserving","direct","lu",13)) with linespoints lw 2 pt 7 title "shape-preserving", \
     csv using 2:(pick("harmonic","direct","ldlt",13)) with linespoints lw 2 pt 5 title "harmonic", \
     csv using 2:(pick("mean-value","bicgstab","ilut",13)) with linespoints lw 1 pt 9 title "mean-value", \
     csv using 2:(pick("uniform","cg","jacobi",13)) with linespoints lw 1 pt 11 title "uniform (Tutte)"
