-- Test tables for tests/robustness/postgres_test.cpp, loaded by scripts/test_postgres.sh as the
-- owner (so a refused write is refused by the read-only transaction, not by a missing privilege).
CREATE TABLE points (
    id    int4 PRIMARY KEY,
    x     float8,
    y     float4,
    z     numeric(10, 3),
    big   int8,
    small int2,
    label text,
    flag  bool,
    numtext varchar(10)   -- numbers stored as text: inferred as numbers, as in a CSV file
);
INSERT INTO points VALUES
    (1, 0.5,  1.25, 10.125, 9000000000, 3, 'alpha', true,  '1.5'),
    (2, 1.5,  NULL, 20.250, 9000000001, 4, 'beta',  false, '2.5'),
    (3, NULL, 3.5,  NULL,   NULL,       5, NULL,    NULL,  'NA'),
    (4, 2.5,  4.75, 40.5,   9000000003, 3, 'alpha', true,  '4'),
    (5, 3.5,  5.0,  50.0,   9000000004, 4, 'gamma', false, NULL);

CREATE TABLE "with space" (a int4, b text);
INSERT INTO "with space" VALUES (1, 'one'), (2, 'two');

CREATE TABLE "quo""te" (q float8);
INSERT INTO "quo""te" VALUES (0.25), (0.75);

-- A name that would be an injection if it were pasted into SQL unquoted.
CREATE TABLE "x; DROP TABLE points; --" (v int4);
INSERT INTO "x; DROP TABLE points; --" VALUES (7), (8), (9);

CREATE SCHEMA other;
CREATE TABLE other.hidden (h int4);
INSERT INTO other.hidden VALUES (11), (12);

CREATE TABLE empty_table (a int4, b text);

CREATE TABLE specials (v float8, n numeric);
INSERT INTO specials VALUES ('NaN', 'NaN'), (1.0, 2.0), (-0.0, 1e-400);

CREATE TABLE infinite (v float8);
INSERT INTO infinite VALUES (1.0), ('Infinity');

CREATE TABLE huge_numeric (n numeric);
INSERT INTO huge_numeric VALUES (1), (1e400);

CREATE TABLE binary_data (b bytea);
INSERT INTO binary_data VALUES ('\x00ff'::bytea);

CREATE TABLE categories (c text, d date);
INSERT INTO categories SELECT 'cat' || g, date '2020-01-01' + g FROM generate_series(1, 2000) AS g;

CREATE VIEW points_view AS SELECT id, x FROM points WHERE id <= 2;
CREATE MATERIALIZED VIEW points_matview AS SELECT id, y FROM points;

CREATE SEQUENCE counter;
