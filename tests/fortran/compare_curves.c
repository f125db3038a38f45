/*
 * Reads punch-curve CSV files written by the die-compaction twins (examples/fortran_dem).
 *
 *   compare_curves same A.csv B.csv [tolerance]
 *       Same number of rows, and every column agrees: prints the largest difference of the punch force relative
 *       to the largest punch force (and pointwise), and fails if it exceeds tolerance (default 0: bit for bit).
 *   compare_curves physics A.csv
 *       Checks the curve is a compaction: the force rises to a clear maximum at the end of the stroke, top and
 *       bottom punch forces agree (quasi-static: no die-wall friction, so they must) while compacting, and the
 *       force has fallen back to 0 when the punch has retracted. Prints the figures.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define COLUMNS 6 /* step, time, displacement, punch force, bottom force, kinetic energy */
#define MAX_ROWS 100000

typedef struct {
    int rows;
    double value[MAX_ROWS][COLUMNS];
} curve;

static int read_curve(const char* path, curve* c) {
    FILE* in = fopen(path, "r");
    if (!in) {
        printf("cannot open %s\n", path);
        return 0;
    }
    char line[1024];
    c->rows = 0;
    if (!fgets(line, sizeof line, in)) {
        printf("%s is empty\n", path);
        fclose(in);
        return 0;
    }
    while (fgets(line, sizeof line, in) && c->rows < MAX_ROWS) {
        char* p = line;
        for (int k = 0; k < COLUMNS; ++k) {
            char* end = NULL;
            c->value[c->rows][k] = strtod(p, &end); /* skips the blanks Fortran's ES format leaves */
            if (end == p) {
                printf("%s row %d: column %d is not a number\n", path, c->rows + 2, k + 1);
                fclose(in);
                return 0;
            }
            p = end;
            if (k + 1 < COLUMNS) {
                if (*p != ',') {
                    printf("%s row %d: expected ',' after column %d\n", path, c->rows + 2, k + 1);
                    fclose(in);
                    return 0;
                }
                ++p;
            }
        }
        ++c->rows;
    }
    fclose(in);
    return c->rows > 0;
}

static curve a, b;

static int same(const char* path_a, const char* path_b, double tolerance) {
    if (!read_curve(path_a, &a) || !read_curve(path_b, &b)) return 1;
    if (a.rows != b.rows) {
        printf("FAIL: %d rows in %s, %d in %s\n", a.rows, path_a, b.rows, path_b);
        return 1;
    }
    double largest_force = 0, largest_difference = 0, pointwise = 0, any_column = 0;
    for (int r = 0; r < a.rows; ++r) {
        largest_force = fmax(largest_force, fabs(b.value[r][3]));
        const double d = fabs(a.value[r][3] - b.value[r][3]);
        largest_difference = fmax(largest_difference, d);
        if (b.value[r][3] != 0) pointwise = fmax(pointwise, d / fabs(b.value[r][3]));
        for (int k = 0; k < COLUMNS; ++k) {
            const double scale = fabs(b.value[r][k]) > 0 ? fabs(b.value[r][k]) : 1;
            any_column = fmax(any_column, fabs(a.value[r][k] - b.value[r][k]) / scale);
        }
    }
    const double relative = largest_force > 0 ? largest_difference / largest_force : largest_difference;
    printf("%d rows; punch force: max |difference| = %.3e N = %.3e of the max force %.6e N; "
           "max pointwise relative difference %.3e; max relative difference over all columns %.3e\n",
           a.rows, largest_difference, relative, largest_force, pointwise, any_column);
    if (relative > tolerance || any_column > fmax(tolerance, 0)) {
        printf("FAIL: the curves differ by more than %.3e\n", tolerance);
        return 1;
    }
    printf("PASS: the curves agree%s\n", any_column == 0 ? " bit for bit" : " within the tolerance");
    return 0;
}

static int physics(const char* path) {
    if (!read_curve(path, &a)) return 1;
    int peak = 0;
    for (int r = 0; r < a.rows; ++r)
        if (a.value[r][3] > a.value[peak][3]) peak = r;
    const double peak_force = a.value[peak][3];
    int failures = 0;
    printf("max punch force %.6e N at displacement %.6e m (row %d of %d); final displacement %.6e m, "
           "final punch force %.6e N\n", peak_force, a.value[peak][2], peak + 1, a.rows, a.value[a.rows - 1][2],
           a.value[a.rows - 1][3]);
    /* The maximum is reached at the deepest point of the stroke (within the last 2 % of the loading rows). */
    int deepest = 0;
    for (int r = 0; r < a.rows; ++r)
        if (a.value[r][2] > a.value[deepest][2]) deepest = r;
    if (abs(peak - deepest) > a.rows / 50) {
        printf("FAIL: the force peaks at row %d, the stroke at row %d\n", peak + 1, deepest + 1);
        ++failures;
    }
    if (!(peak_force > 10.0)) {
        printf("FAIL: no compaction force (max %.3e N)\n", peak_force);
        ++failures;
    }
    /* Quasi-static: with frictionless die walls, the bottom punch carries the top punch's force. */
    double worst = 0;
    for (int r = 0; r <= deepest; ++r)
        if (a.value[r][3] > 0.25 * peak_force)
            worst = fmax(worst, fabs(a.value[r][3] - a.value[r][4]) / a.value[r][3]);
    printf("while compacting (force > 25 %% of max): |top - bottom| / top <= %.3f\n", worst);
    if (worst > 0.15) {
        printf("FAIL: top and bottom punch forces differ by more than 15 %%: not quasi-static\n");
        ++failures;
    }
    /* Retracted: the compact has unloaded elastically and lost touch with the top punch. */
    if (a.value[a.rows - 1][3] != 0) {
        printf("FAIL: the punch still pushes after retraction\n");
        ++failures;
    }
    int zero = deepest;
    while (zero < a.rows && a.value[zero][3] > 0) ++zero;
    if (zero < a.rows)
        printf("the punch force is 0 again after a retraction of %.3e m (elastic spring-back of the compact)\n",
               a.value[deepest][2] - a.value[zero][2]);
    printf(failures ? "FAIL\n" : "PASS\n");
    return failures ? 1 : 0;
}

int main(int argc, char** argv) {
    if (argc >= 4 && strcmp(argv[1], "same") == 0) return same(argv[2], argv[3], argc >= 5 ? atof(argv[4]) : 0.0);
    if (argc == 3 && strcmp(argv[1], "physics") == 0) return physics(argv[2]);
    printf("usage: compare_curves same A.csv B.csv [tolerance] | compare_curves physics A.csv\n");
    return 2;
}
