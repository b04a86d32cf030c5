// Names are data, judged by the languages' own tools: every generated program with hostile names (the corpus of
// tst_names) compiled by the host C++ compiler (-fsyntax-only, trigraphs on, warnings as errors) and preprocessed
// to the same tokens as with plain names; the MicroPython module parsed by Python to the same tree, imported with a
// stand-in `machine` without printing anything, its JOINTS read back as the names; the Maestro script run by the
// suites' interpreter to the same targets.

#include "export-support/maestrointerpreter.h"
#include "support/codeoracle.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace gs;

namespace {

struct Tool {
    int code = -1;
    QByteArray out, err;
};

Tool runTool(const QString& program, const QStringList& args)
{
    QProcess p;
    p.start(program, args);
    Tool t;
    if (!p.waitForFinished(120000))
        return t;
    t.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    t.out = p.readAllStandardOutput();
    t.err = p.readAllStandardError();
    return t;
}

QString python()
{
    return QFileInfo::exists(QStringLiteral("/usr/bin/python3")) ? QStringLiteral("/usr/bin/python3")
                                                                 : QStandardPaths::findExecutable("python3");
}

// Imports the module with stand-ins of MicroPython's machine module, then prints IMPORTED and its JOINTS as JSON:
// anything before IMPORTED is the module's own doing.
constexpr const char* kImport = R"(import importlib.util, json, sys, types
m = types.ModuleType("machine")
m.Pin = m.PWM = object
sys.modules["machine"] = m
spec = importlib.util.spec_from_file_location("walk", sys.argv[1])
mod = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mod)
print("IMPORTED")
print(json.dumps(list(mod.JOINTS)))
)";

}  // namespace

class TestExportNames : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    QString write(const QString& name, const QByteArray& text)
    {
        QFile f(m_dir.filePath(name));
        if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
            return QString();
        return f.fileName();
    }
    /// The C++ compiler's verdict (-fsyntax-only) and the tokens it sees (-E -P), for `file`.
    std::pair<Tool, Tool> compile(const QString& file)
    {
        const QStringList common{QStringLiteral("-std=c++17"),
                                 QStringLiteral("-trigraphs"),
                                 QStringLiteral("-I"),
                                 QStringLiteral(GAITSWARM_EXPORT_SUPPORT),
                                 QStringLiteral("-I"),
                                 m_dir.path(),
                                 QStringLiteral("-x"),
                                 QStringLiteral("c++"),
                                 file};
        return {runTool(QStringLiteral(GAITSWARM_HOST_CXX),
                        QStringList{QStringLiteral("-fsyntax-only"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"),
                                    QStringLiteral("-Werror")} +
                            common),
                runTool(QStringLiteral(GAITSWARM_HOST_CXX),
                        QStringList{QStringLiteral("-E"), QStringLiteral("-P")} + common)};
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void theCompilersSeeTheSameProgram_data()
    {
        QTest::addColumn<QString>("name");
        for (const auto& [tag, name] : test::hostileNames())
            QTest::addRow("%s", tag) << name;
    }
    void theCompilersSeeTheSameProgram()
    {
        QFETCH(QString, name);
        const auto plain = test::everyProgram(QStringLiteral("kit"), QStringLiteral("walk.json"), QStringLiteral("j"));
        const auto named = test::everyProgram(name, name, name);
        // The header through a translation unit of its own (a header as the main file warns of #pragma once).
        QVERIFY(!write(QStringLiteral("main.cpp"), "#include \"walk.h\"\nint main() { return gs_frames[0][0]; }\n")
                     .isEmpty());
        std::pair<Tool, Tool> seen[2][2];
        for (int k = 0; k < 2; ++k) {
            const auto& programs = k == 0 ? plain : named;
            QVERIFY(!write(QStringLiteral("walk.h"), programs[0].text).isEmpty());
            seen[k][0] = compile(m_dir.filePath(QStringLiteral("main.cpp")));
            const QString sketch = write(QStringLiteral("walk.ino"), programs[1].text);
            QVERIFY(!sketch.isEmpty());
            seen[k][1] = compile(sketch);
        }
        for (int f = 0; f < 2; ++f) {
            const char* what = f == 0 ? "c-header" : "arduino";
            QVERIFY2(seen[1][f].first.code == 0, qPrintable(what + (": " + seen[1][f].first.err)));
            QVERIFY2(seen[1][f].second.code == 0 && !seen[1][f].second.out.isEmpty(), what);
            QVERIFY2(
                seen[1][f].second.out == seen[0][f].second.out,
                qPrintable(QStringLiteral("%1: the preprocessed program differs from the plain names'").arg(what)));
        }
    }

    void pythonReadsTheSameModule_data() { theCompilersSeeTheSameProgram_data(); }
    void pythonReadsTheSameModule()
    {
        if (python().isEmpty())
            QSKIP("no python3 (./tools/deps.sh installs it)");
        QFETCH(QString, name);
        // The comments: the tree Python parses is the plain names' tree.
        const QByteArray plain =
            test::everyProgram(QStringLiteral("kit"), QStringLiteral("walk.json"), QString())[2].text;
        const QByteArray hostile = test::everyProgram(name, name, QString())[2].text;
        const QString dump =
            QStringLiteral("import ast, sys; print(ast.dump(ast.parse(open(sys.argv[1], 'rb').read())))");
        const Tool a = runTool(python(), {QStringLiteral("-c"), dump, write(QStringLiteral("plain.py"), plain)});
        const Tool b = runTool(python(), {QStringLiteral("-c"), dump, write(QStringLiteral("hostile.py"), hostile)});
        QVERIFY2(a.code == 0 && b.code == 0, b.err.constData());
        QVERIFY(a.out == b.out);
        // The string literals: imported, the module prints nothing and its JOINTS are the names.
        const QByteArray joints = test::everyProgram(name, name, name)[2].text;
        const Tool run = runTool(
            python(), {QStringLiteral("-c"), QString::fromLatin1(kImport), write(QStringLiteral("walk.py"), joints)});
        QVERIFY2(run.code == 0, run.err.constData());
        QVERIFY2(run.out.startsWith("IMPORTED\n"), run.out.left(200).constData());
        QCOMPARE(run.out.count('\n'), 2);
        const QJsonArray got = QJsonDocument::fromJson(run.out.mid(9)).array();
        QCOMPARE(got.size(), 6);
        for (qsizetype i = 0; i < got.size(); ++i)
            QCOMPARE(got[i].toString(), name + QString::number(i));
    }

    void theMaestroRunsTheSameScript_data() { theCompilersSeeTheSameProgram_data(); }
    void theMaestroRunsTheSameScript()
    {
        QFETCH(QString, name);
        const test::MaestroRun a =
            test::runMaestro(test::everyProgram(QStringLiteral("kit"), QString(), QString())[3].text);
        const test::MaestroRun b = test::runMaestro(test::everyProgram(name, name, name)[3].text);
        QVERIFY2(a.error.isEmpty() && b.error.isEmpty(), qPrintable(b.error));
        QCOMPARE(b.bytes, a.bytes);
        QCOMPARE(b.endMs, a.endMs);
        QCOMPARE(b.targets.size(), a.targets.size());
        for (size_t i = 0; i < a.targets.size(); ++i)
            QVERIFY(b.targets[i].ms == a.targets[i].ms && b.targets[i].target == a.targets[i].target);
    }
};

QTEST_GUILESS_MAIN(TestExportNames)
#include "tst_exportnames.moc"
